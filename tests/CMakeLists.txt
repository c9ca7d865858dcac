# integration tests of the command-line tool
if(KSOBI_BUILD_TESTS)
  add_test(NAME cli_end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:ksobi> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli_end_to_end PROPERTIES TIMEOUT 300)
endif()
