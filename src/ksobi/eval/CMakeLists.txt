add_library(ksobi_eval
  backend.cc
  optimization_run.cc
  run_problem.cc
  validation.cc
  mpi/mpi_backend.cc
)
target_link_libraries(ksobi_eval PUBLIC ksobi_results ksobi_optimize ksobi_task ksobi_reduce ksobi_sim_mujoco Threads::Threads)
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND AND KSOBI_WITH_MPI)
  target_link_libraries(ksobi_eval PRIVATE MPI::MPI_CXX)
  target_compile_definitions(ksobi_eval PRIVATE KSOBI_HAVE_MPI=1)
  message(STATUS "ksobi: MPI backend enabled")
else()
  message(STATUS "ksobi: MPI backend not available (install libopenmpi-dev)")
endif()

ksobi_add_test(ksobi_eval_test SOURCES test/backend_test.cc test/optimization_run_test.cc test/validation_test.cc LIBS ksobi_eval)
