# google-benchmark micro benchmarks of the hot paths. Run: build/release/bench/bdpgo_micro_benchmarks
add_executable(bdpgo_micro_benchmarks
  core_benchmark.cpp io_benchmark.cpp partition_benchmark.cpp solver_benchmark.cpp)
target_link_libraries(bdpgo_micro_benchmarks PRIVATE bdpgo::io bdpgo::partition bdpgo::solver benchmark::benchmark_main)
bdpgo_configure_target(bdpgo_micro_benchmarks)
