add_library(ksobi_behavior
  kickoff_objective.cc
)
target_link_libraries(ksobi_behavior PUBLIC ksobi_eval ksobi_task ksobi_reduce ksobi_optimize ksobi_sim_mujoco)

ksobi_add_test(ksobi_behavior_test SOURCES test/kickoff_objective_test.cc LIBS ksobi_behavior)
