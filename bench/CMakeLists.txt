# Google Benchmark programs (speed is measured here and by `ksobi bench`, never in tests)
add_executable(ksobi_bench_world world_bench.cc)
target_link_libraries(ksobi_bench_world PRIVATE ksobi_sim_mujoco benchmark::benchmark benchmark::benchmark_main)

add_executable(ksobi_bench_net net_bench.cc)
target_link_libraries(ksobi_bench_net PRIVATE ksobi_net benchmark::benchmark benchmark::benchmark_main)

add_executable(ksobi_bench_kinematics kinematics_bench.cc)
target_link_libraries(ksobi_bench_kinematics PRIVATE ksobi_kinematics benchmark::benchmark benchmark::benchmark_main)

add_executable(ksobi_bench_approach approach_bench.cc)
target_link_libraries(ksobi_bench_approach PRIVATE ksobi_behavior benchmark::benchmark benchmark::benchmark_main)
