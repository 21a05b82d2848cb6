bdpgo_add_module(core
  SOURCES core/assert.cpp core/clock.cpp core/clock_noise.cpp core/split_cpu_timer.cpp core/costs.cpp core/warm_heap.cpp core/elimination.cpp core/turn_order.cpp core/event_queue.cpp
          core/pose.cpp core/pose_graph.cpp
          core/rng.cpp core/status.cpp core/types.cpp
  DEPS Eigen3::Eigen fmt::fmt)
target_link_libraries(bdpgo_core PRIVATE SuiteSparse::AMD)

bdpgo_add_module(io
  SOURCES io/dataset.cpp io/g2o_reader.cpp io/g2o_writer.cpp io/initial_values.cpp
          io/multi_robot.cpp io/generators/grid3d.cpp io/generators/manhattan.cpp
          io/generators/registry.cpp io/generators/sphere.cpp io/generators/synthesis.cpp
          io/generators/torus.cpp
  DEPS bdpgo::core spdlog::spdlog)

bdpgo_add_module(partition
  SOURCES partition/connectivity_fixer.cpp partition/contract.cpp partition/factor_work.cpp
          partition/fennel.cpp
          partition/incremental_partitioner.cpp partition/metis_backend.cpp
          partition/measured_work.cpp partition/metrics.cpp partition/partition.cpp partition/repartitioner.cpp
          partition/scotch_backend.cpp partition/ura_pick_backend.cpp partition/work.cpp
  DEPS bdpgo::core)
target_link_libraries(bdpgo_partition PRIVATE METIS::METIS SCOTCH::SCOTCH)

bdpgo_add_module(solver
  SOURCES solver/asapp.cpp solver/asapp_local.cpp solver/asapp_robot.cpp solver/block_cholesky.cpp solver/block_pattern.cpp solver/block_sparse_matrix.cpp solver/central.cpp
          solver/chordal_initialization.cpp solver/coarse_rotation.cpp solver/coarse_system.cpp solver/coarse_translation.cpp solver/dgs.cpp solver/dgs_local.cpp solver/dgs_robot.cpp
          solver/fill_reducing_ordering.cpp solver/local_cholesky.cpp solver/pose_problem.cpp solver/riemannian.cpp
          solver/robot_problem.cpp solver/round_timer.cpp solver/summary.cpp
          solver/trajectory_error.cpp
  DEPS bdpgo::core Ceres::ceres)
target_link_libraries(bdpgo_solver PRIVATE METIS::METIS SuiteSparse::CHOLMOD)

bdpgo_add_module(swarm
  SOURCES swarm/agent.cpp swarm/dpgo_session.cpp swarm/keyframe_store.cpp swarm/membership.cpp
          swarm/messages.cpp
  DEPS bdpgo::partition bdpgo::solver spdlog::spdlog)

bdpgo_add_module(sim
  SOURCES sim/path_cover.cpp sim/scenario.cpp sim/scenario_io.cpp sim/sim_network.cpp sim/swarm_simulation.cpp
  DEPS bdpgo::io bdpgo::solver bdpgo::swarm)

# net_lcm: the only module that links LCM (found by pkg-config: Debian ships no CMake config).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET GLOBAL lcm)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
find_program(LCM_GEN lcm-gen REQUIRED)
set(lcm_generated ${PROJECT_BINARY_DIR}/generated)
set(lcm_packet_header ${lcm_generated}/bdpgo_lcm/packet_t.hpp)
add_custom_command(
  OUTPUT ${lcm_packet_header}
  COMMAND ${LCM_GEN} --cpp --cpp-hpath ${lcm_generated} ${PROJECT_SOURCE_DIR}/msgs/packet_t.lcm
  DEPENDS ${PROJECT_SOURCE_DIR}/msgs/packet_t.lcm
  COMMENT "lcm-gen msgs/packet_t.lcm")
add_custom_target(bdpgo_lcm_types DEPENDS ${lcm_packet_header})

bdpgo_add_module(net_lcm
  SOURCES net_lcm/chunking.cpp net_lcm/lcm_link.cpp net_lcm/lcm_transport.cpp
          net_lcm/replay_window.cpp net_lcm/swarm_key.cpp net_lcm/wire_codec.cpp
  DEPS bdpgo::swarm spdlog::spdlog Threads::Threads)
add_dependencies(bdpgo_net_lcm bdpgo_lcm_types)
# Generated code is not ours: its include path is a system one, so its warnings stay quiet.
target_include_directories(bdpgo_net_lcm SYSTEM PRIVATE ${lcm_generated})
target_link_libraries(bdpgo_net_lcm PRIVATE PkgConfig::LCM PkgConfig::SODIUM)
