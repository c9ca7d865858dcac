# ksobi serve: the embedded world behind SimSpark's agent and monitor protocols
add_library(ksobi_server
  server.cc
  trainer_limits.cc
  vision.cc
)
add_library(ksobi::server ALIAS ksobi_server)
target_link_libraries(ksobi_server PUBLIC ksobi_net ksobi_sim_mujoco)

# as ksobi_add_test, with the test names prefixed "server." so that `ctest -R server` finds them
if(KSOBI_BUILD_TESTS)
  add_executable(ksobi_server_test
    test/hostile_test.cc
    test/server_test.cc
    test/vision_test.cc
  )
  target_link_libraries(ksobi_server_test PRIVATE ksobi_server Threads::Threads GTest::gtest
                        GTest::gtest_main)
  gtest_discover_tests(ksobi_server_test TEST_PREFIX "server." DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 120)
endif()
