# the robot's behaviours on skills and the simulator interface: the walk engine (issue 19)
add_library(ksobi_behavior
  walk/walk_params.cc
  walk/walk_engine.cc
  walk/walk_episode.cc
  walk/walk_course.cc
  fall/fall.cc
  fall/fall_over.cc
  fall/getup_episode.cc
  approach/stabilizer.cc
  approach/plant_step.cc
  approach/approach.cc
  approach/approach_eval.cc
  team/team_config.cc
  team/team.cc
  team/game.cc
  team/agent.cc
  team/model_view.cc
  team/rules_check.cc
  worldmodel/world_model.cc
  worldmodel/world_model_eval.cc
  worldmodel/modelled_world.cc
)
add_library(ksobi::behavior ALIAS ksobi_behavior)
target_link_libraries(ksobi_behavior PUBLIC ksobi_kinematics ksobi_skill ksobi_sim ksobi_task ksobi_results ksobi_net
  nlohmann_json::nlohmann_json)

ksobi_add_test(ksobi_behavior_test
  SOURCES
    test/walk_params_test.cc
    test/walk_engine_test.cc
    test/walk_episode_test.cc
    test/walk_course_test.cc
    test/fall_test.cc
    test/getup_episode_test.cc
    test/stabilizer_test.cc
    test/approach_test.cc
    test/team_config_test.cc
    test/game_test.cc
    test/world_model_test.cc
    test/agent_test.cc
  LIBS ksobi_behavior ksobi_sim_worlds
)
