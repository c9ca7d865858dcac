# the world factory: the only code above the backends that knows both
add_library(ksobi_sim_worlds
  worlds.cc
)
target_link_libraries(ksobi_sim_worlds PUBLIC ksobi_sim ksobi_sim_mujoco ksobi_sim_simspark)

