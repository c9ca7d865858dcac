add_library(ksobi_learn
  choice.cc
  demo.cc
  getup_objective.cc
  getup_run.cc
  kick_objective.cc
  kick_run.cc
  kickoff_objective.cc
  kickoff_run.cc
  observe.cc
  run.cc
  supervise.cc
  walk_objective.cc
  walk_run.cc
  games_run.cc
  agent_run.cc
  server_game.cc
  approach_objective.cc
  approach_run.cc
  param_space.cc
  world_config.cc
)
target_link_libraries(ksobi_learn PUBLIC ksobi_eval ksobi_sampling ksobi_task ksobi_reduce
  ksobi_results ksobi_sim_worlds ksobi_behavior)

ksobi_add_test(ksobi_learn_test
  SOURCES test/getup_objective_test.cc test/kick_objective_test.cc
    test/kickoff_objective_test.cc test/learn_test.cc test/supervise_test.cc test/walk_run_test.cc
    test/games_run_test.cc
  LIBS ksobi_learn)
