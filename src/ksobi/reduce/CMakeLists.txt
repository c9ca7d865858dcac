add_library(ksobi_reduce parametrization.cc)
target_link_libraries(ksobi_reduce PUBLIC ksobi_skill PRIVATE nlohmann_json::nlohmann_json)

ksobi_add_test(ksobi_reduce_test SOURCES test/parametrization_test.cc LIBS ksobi_reduce)
