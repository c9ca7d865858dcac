add_library(ksobi_sim
  perception.cc
  scene.cc
  play_mode.cc
  referee.cc
  self_collision.cc
  trace.cc
  trials.cc
  vision.cc
)
target_link_libraries(ksobi_sim PUBLIC ksobi_robot)

add_library(ksobi_sim_mujoco
  mujoco/mjcf_builder.cc
  mujoco/mujoco_world.cc
  mujoco/ode_contact.cc
)
target_link_libraries(ksobi_sim_mujoco PUBLIC ksobi_sim PRIVATE ksobi::mujoco)

ksobi_add_test(ksobi_sim_test SOURCES test/referee_test.cc test/self_collision_test.cc test/vision_test.cc
  LIBS ksobi_sim)
ksobi_add_test(ksobi_sim_mujoco_test
  SOURCES mujoco/test/mujoco_world_test.cc mujoco/test/calibration_test.cc mujoco/test/trace_test.cc
          mujoco/test/ode_contact_test.cc mujoco/test/kinematics_crosscheck_test.cc
          mujoco/test/vision_world_test.cc
  LIBS ksobi_sim_mujoco ksobi_kinematics ksobi::mujoco Threads::Threads)
