add_library(ksobi_task
  kick_task.cc
  fitness.cc
  evaluate.cc
  formation.cc
  kickoff_task.cc
  start_search.cc
)
target_link_libraries(ksobi_task PUBLIC ksobi_skill ksobi_sim ksobi_sim_mujoco Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)

ksobi_add_test(ksobi_task_test
  SOURCES test/kick_task_test.cc test/fitness_test.cc test/start_search_test.cc
  LIBS ksobi_task ksobi_sim_mujoco)

ksobi_add_test(ksobi_kickoff_task_test
  SOURCES test/kickoff_task_test.cc test/formation_test.cc
  LIBS ksobi_task ksobi_sim_mujoco)
