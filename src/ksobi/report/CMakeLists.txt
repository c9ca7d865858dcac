add_library(ksobi_report
  svg.cc
  report.cc
  kickoff_report.cc
  approach_report.cc
  games_report.cc
)
target_link_libraries(ksobi_report PUBLIC ksobi_common ksobi_results PRIVATE ksobi_learn nlohmann_json::nlohmann_json)

ksobi_add_test(ksobi_report_test SOURCES test/report_test.cc LIBS ksobi_report)
ksobi_add_test(ksobi_kickoff_report_test SOURCES test/kickoff_report_test.cc LIBS ksobi_report)
ksobi_add_test(ksobi_approach_report_test SOURCES test/approach_report_test.cc LIBS ksobi_report)
ksobi_add_test(ksobi_games_report_test SOURCES test/games_report_test.cc LIBS ksobi_report ksobi_learn)
