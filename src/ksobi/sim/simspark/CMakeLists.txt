# the network world: sim::Simulator over SimSpark's agent and monitor / trainer protocols
add_library(ksobi_sim_simspark
  simspark_world.cc
  monitor_link.cc
)
add_library(ksobi::sim_simspark ALIAS ksobi_sim_simspark)
target_link_libraries(ksobi_sim_simspark PUBLIC ksobi_sim ksobi_net)

ksobi_add_test(ksobi_sim_simspark_test
  SOURCES
    test/address_test.cc
    test/simspark_world_test.cc
  LIBS ksobi_sim_simspark Threads::Threads
)
