add_library(ksobi_optimize
  benchmark.cc
  benchmark_functions.cc
  bounds.cc
  checkpoint.cc
  cmaes.cc
  strategy_parameters.cc
  symmetric_eigen.cc
  termination.cc
)
target_link_libraries(ksobi_optimize PUBLIC ksobi_common PRIVATE nlohmann_json::nlohmann_json Threads::Threads)

ksobi_add_test(ksobi_optimize_test
  SOURCES
    test/allocation_test.cc
    test/benchmark_test.cc
    test/bounds_test.cc
    test/checkpoint_test.cc
    test/cmaes_test.cc
    test/strategy_parameters_test.cc
    test/symmetric_eigen_test.cc
  LIBS ksobi_optimize
)
