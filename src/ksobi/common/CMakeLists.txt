add_library(ksobi_common
  file_io.cc
  json.cc
  error.cc
  rng.cc
)
target_include_directories(ksobi_common PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ksobi_common PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_definitions(ksobi_common PUBLIC KSOBI_VERSION="${PROJECT_VERSION}")

ksobi_add_test(ksobi_common_test SOURCES test/rng_test.cc test/record_test.cc LIBS ksobi_common)
