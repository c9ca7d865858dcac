# leg kinematics below behaviour: forward kinematics, centre of mass, analytic leg IK
add_library(ksobi_kinematics
  forward_kinematics.cc
  kinematic_model.cc
  leg_ik.cc
)
add_library(ksobi::kinematics ALIAS ksobi_kinematics)
target_link_libraries(ksobi_kinematics PUBLIC ksobi_robot)

ksobi_add_test(ksobi_kinematics_test
  SOURCES
    test/allocation_test.cc
    test/forward_kinematics_test.cc
    test/leg_ik_test.cc
    test/pose_test.cc
  LIBS ksobi_kinematics
)
