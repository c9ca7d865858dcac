add_library(ksobi_results
  kick_summary.cc
  proportion.cc
  sample.cc
  stats.cc
)
target_link_libraries(ksobi_results PUBLIC ksobi_common)

ksobi_add_test(ksobi_results_test SOURCES test/results_test.cc LIBS ksobi_results)
