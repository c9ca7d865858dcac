add_executable(ksobi
  main.cc
  bench_sim.cc
  calibrate.cc
  skill_verbs.cc
  evaluate_verb.cc
  reduce_verb.cc
  observe_verb.cc
  optimize_verb.cc
  bench_cmaes.cc
  report_verb.cc
  demo.cc
  bench_evaluate.cc
  serve_verb.cc
  bench_serve.cc
  bench_soak.cc
  kickoff_verb.cc
  cli_errors.cc
  sim_options.cc
  trace_verb.cc
  transfer_verb.cc
  console.cc
  supervise_verb.cc
  walk_verb.cc
  game_verb.cc
  agent_verb.cc
  rules_verb.cc
  getup_verb.cc
  approach_verb.cc
  bench_walk.cc
  worldmodel_verb.cc
)
target_link_libraries(ksobi PRIVATE ksobi_behavior ksobi_learn ksobi_server ksobi_report ksobi_eval ksobi_optimize ksobi_sampling ksobi_reduce ksobi_task ksobi_skill ksobi_sim_worlds ksobi_sim_mujoco ksobi_sim_simspark ksobi::mujoco CLI11::CLI11 nlohmann_json::nlohmann_json)
# the CLI lives at build/ksobi
target_compile_definitions(ksobi PRIVATE KSOBI_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
set_target_properties(ksobi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
