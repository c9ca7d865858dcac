add_library(ksobi_skill
  skill.cc
  executor.cc
  episode.cc
  runner.cc
  formats/json_format.cc
  formats/skl.cc
  formats/fcp_xml.cc
  formats/skill_io.cc
)
target_link_libraries(ksobi_skill PUBLIC ksobi_sim PRIVATE nlohmann_json::nlohmann_json ${PUGIXML_LIBRARY})
target_include_directories(ksobi_skill PRIVATE ${PUGIXML_INCLUDE_DIR})

ksobi_add_test(ksobi_skill_test
  SOURCES test/skill_test.cc test/executor_test.cc test/episode_test.cc test/json_format_test.cc
          formats/test/skl_test.cc formats/test/fcp_xml_test.cc test/skill_sim_test.cc test/skill_io_test.cc
  LIBS ksobi_skill ksobi_sim_mujoco)
