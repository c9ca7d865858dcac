# the SimSpark protocol: s-expressions, framing, sockets, typed messages; knows no simulator
add_library(ksobi_net
  framing.cc
  messages.cc
  monitor.cc
  sexp.cc
  socket.cc
)
add_library(ksobi::net ALIAS ksobi_net)
target_link_libraries(ksobi_net PUBLIC ksobi_common)

ksobi_add_test(ksobi_net_test
  SOURCES
    test/allocation_test.cc
    test/framing_test.cc
    test/messages_test.cc
    test/monitor_test.cc
    test/sexp_test.cc
    test/socket_test.cc
  LIBS ksobi_net Threads::Threads
)
# the whole suite as one ctest entry too, so that `ctest -R net` selects it (the discovered
# tests are named by their gtest names only)
if(KSOBI_BUILD_TESTS)
  add_test(NAME ksobi_net_suite COMMAND ksobi_net_test)
endif()
