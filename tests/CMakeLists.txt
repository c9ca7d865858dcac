# integration tests of the command-line tool
ksobi_add_test(ksobi_integration_test SOURCES teacher_test.cc LIBS ksobi_task ksobi_sampling ksobi_reduce ksobi_sim_mujoco)
if(KSOBI_BUILD_TESTS)
  target_compile_definitions(ksobi_integration_test PRIVATE KSOBI_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  add_test(NAME cli_end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:ksobi> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli_end_to_end PROPERTIES TIMEOUT 300)
  # the figures in the README's example comments are what those commands print (seconds)
  add_test(NAME readme_examples COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_test.py $<TARGET_FILE:ksobi> ${PROJECT_SOURCE_DIR})
  set_tests_properties(readme_examples PROPERTIES TIMEOUT 120)
endif()

# the kick episode through the SimSpark protocols against the in-process server
ksobi_add_test(ksobi_network_test SOURCES network_test.cc LIBS ksobi_server ksobi_sim_simspark ksobi_task ksobi_skill ksobi_sim_mujoco)
ksobi_add_test(ksobi_worlds_test SOURCES worlds_test.cc LIBS ksobi_sim_worlds ksobi_server Threads::Threads)
if(KSOBI_BUILD_TESTS)
  target_compile_definitions(ksobi_network_test PRIVATE KSOBI_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

# the MPI backend under mpirun (3 ranks on this machine's 2 cores)
find_package(MPI COMPONENTS CXX QUIET)
if(KSOBI_BUILD_TESTS AND MPI_CXX_FOUND AND KSOBI_WITH_MPI)
  add_executable(ksobi_mpi_backend_check mpi_backend_check.cc)
  target_link_libraries(ksobi_mpi_backend_check PRIVATE ksobi_eval)
  add_test(NAME mpi_backend COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np 3 $<TARGET_FILE:ksobi_mpi_backend_check>)
  set_tests_properties(mpi_backend PROPERTIES TIMEOUT 120 PASS_REGULAR_EXPRESSION "MPI CHECK OK"
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  # a killed worker rank under `ksobi supervise`, a stopped one with --job-timeout 2
  add_test(NAME mpi_lost_worker COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_lost_worker_test.sh $<TARGET_FILE:ksobi> ${PROJECT_SOURCE_DIR})
  set_tests_properties(mpi_lost_worker PROPERTIES TIMEOUT 300)
  # games under MPI: the same per-game results as the thread backend
  add_test(NAME mpi_games COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_games_test.sh $<TARGET_FILE:ksobi>)
  set_tests_properties(mpi_games PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "MPI GAMES OK")
endif()

# against the league's real server, rcssserver3d (tools/rcss.sh; skipped with the reason when not installed)
if(KSOBI_BUILD_TESTS)
  add_test(NAME real_server COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/real_server_test.sh $<TARGET_FILE:ksobi> ${PROJECT_SOURCE_DIR})
  set_tests_properties(real_server PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()
