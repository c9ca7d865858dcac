add_library(ksobi_robot
  joints.cc
  nao.cc
)
target_link_libraries(ksobi_robot PUBLIC ksobi_common)

ksobi_add_test(ksobi_robot_test SOURCES test/nao_test.cc LIBS ksobi_robot)
