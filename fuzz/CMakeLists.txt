# libFuzzer targets (clang only, -DKSOBI_BUILD_FUZZ=ON); tools/fuzz.sh configures them in
# build-fuzz/ and runs each for a bounded time. The net sources are compiled a second time
# here with coverage instrumentation and address + undefined sanitizers.
set(KSOBI_FUZZ_SANITIZERS address,undefined)

get_target_property(ksobi_net_sources ksobi_net SOURCES)
get_target_property(ksobi_net_dir ksobi_net SOURCE_DIR)
list(TRANSFORM ksobi_net_sources PREPEND "${ksobi_net_dir}/")
add_library(ksobi_net_fuzz STATIC ${ksobi_net_sources})
target_link_libraries(ksobi_net_fuzz PUBLIC ksobi_common)
target_compile_options(ksobi_net_fuzz PUBLIC
  -fsanitize=fuzzer-no-link,${KSOBI_FUZZ_SANITIZERS} -fno-sanitize-recover=all
  -fno-omit-frame-pointer -g)

foreach(fuzzer sexp_fuzz messages_fuzz)
  add_executable(${fuzzer} ${fuzzer}.cc)
  target_link_libraries(${fuzzer} PRIVATE ksobi_net_fuzz)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer,${KSOBI_FUZZ_SANITIZERS})
endforeach()
