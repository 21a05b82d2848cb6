add_executable(bdpgo
  main.cpp agent_options.cpp agent_state.cpp command_agent.cpp command_replay.cpp benchmark_datasets.cpp cli_common.cpp command_bench.cpp command_bench_lcm.cpp command_bench_paper.cpp command_bench_partition.cpp command_bench_split.cpp
  command_bench_solvers.cpp command_demo.cpp command_generate.cpp command_info.cpp
  command_partition.cpp command_plot.cpp plot_convergence.cpp plot_layout.cpp plot_metrics.cpp plot_partition.cpp plot_subswarms.cpp command_scenario.cpp command_simulate.cpp command_solve.cpp distributed_solve.cpp
  graph_statistics.cpp link_options.cpp paper_tables.cpp partition_run.cpp partitioner_options.cpp paper_stages.cpp progress.cpp results_page.cpp
  scenario_replay.cpp simulation_report.cpp solve_log.cpp solve_report.cpp svg.cpp table.cpp)
target_link_libraries(bdpgo PRIVATE bdpgo::io bdpgo::partition bdpgo::sim bdpgo::solver bdpgo::swarm bdpgo::net_lcm CLI11::CLI11 nlohmann_json::nlohmann_json
                                    spdlog::spdlog)
bdpgo_configure_target(bdpgo)
# The results page names the build it was measured with.
target_compile_definitions(bdpgo PRIVATE BDPGO_BUILD_TYPE="$<IF:$<CONFIG:>,unknown build type,$<CONFIG>>")
