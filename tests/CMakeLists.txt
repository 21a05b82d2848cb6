include(GoogleTest)

# Builders, matchers and paths shared by every test.
add_library(bdpgo_testing STATIC testing/testing.cpp)
target_include_directories(bdpgo_testing PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bdpgo_testing PUBLIC bdpgo::io bdpgo::partition bdpgo::solver GTest::gtest)
target_compile_definitions(bdpgo_testing PUBLIC
  BDPGO_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  BDPGO_SHARED_DATASETS_DIR="${PROJECT_SOURCE_DIR}/../shared/datasets")
bdpgo_configure_target(bdpgo_testing)

bdpgo_add_test(core_test
  SOURCES core/clock_noise_test.cpp core/clock_test.cpp core/split_cpu_timer_test.cpp core/costs_test.cpp core/elimination_test.cpp core/turn_order_test.cpp core/pose_graph_test.cpp core/pose_test.cpp core/rng_test.cpp core/warm_heap_test.cpp
          core/status_test.cpp
  DEPS bdpgo::core)
bdpgo_add_test(io_test
  SOURCES io/g2o_reader_test.cpp io/g2o_writer_test.cpp io/generators_test.cpp
          io/multi_robot_test.cpp io/shared_datasets_test.cpp
  DEPS bdpgo::io)
bdpgo_add_test(partition_test
  SOURCES partition/connectivity_fixer_test.cpp partition/factor_work_test.cpp
          partition/fennel_test.cpp partition/measured_work_test.cpp partition/metrics_test.cpp
          partition/incremental_partitioner_test.cpp partition/repartitioner_test.cpp
  DEPS bdpgo::partition)
bdpgo_add_test(solver_test
  SOURCES solver/central_test.cpp solver/asapp_test.cpp solver/coarse_correction_test.cpp solver/chordal_initialization_test.cpp solver/dgs_test.cpp
          solver/fill_reducing_ordering_test.cpp solver/local_linear_algebra_test.cpp
          solver/reference_optima_test.cpp
          solver/trajectory_error_test.cpp
  DEPS bdpgo::solver bdpgo::partition METIS::METIS SuiteSparse::CHOLMOD)
# White-box tests of private solver pieces include their headers from src/.
target_include_directories(solver_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
bdpgo_add_test(endtoend_test
  SOURCES endtoend/cli_test.cpp
  DEPS bdpgo::io nlohmann_json::nlohmann_json)
add_dependencies(endtoend_test bdpgo)
# The swarm across network namespaces: 5 agent processes, cuts, a split, loss, a crash, an intruder.
add_executable(swarm_intruder endtoend/swarm_intruder.cpp)
target_link_libraries(swarm_intruder PRIVATE bdpgo::net_lcm PkgConfig::LCM nlohmann_json::nlohmann_json)
bdpgo_configure_target(swarm_intruder)
add_executable(swarm_e2e_check endtoend/swarm_e2e_check.cpp)
target_link_libraries(swarm_e2e_check PRIVATE bdpgo::sim nlohmann_json::nlohmann_json)
bdpgo_configure_target(swarm_e2e_check)
add_test(NAME SwarmAcrossNetworkNamespaces
         COMMAND ${PROJECT_SOURCE_DIR}/tests/endtoend/swarm_netns_test.sh $<TARGET_FILE:bdpgo>
                 $<TARGET_FILE:swarm_intruder> $<TARGET_FILE:swarm_e2e_check>)
# Alone: its agents keep 0.5 s peer timeouts, which a loaded machine could stretch.
set_tests_properties(SwarmAcrossNetworkNamespaces PROPERTIES TIMEOUT 400 RUN_SERIAL TRUE)
bdpgo_add_test(sim_test
  SOURCES sim/scenario_io_test.cpp sim/scenario_test.cpp sim/sim_network_test.cpp
          sim/swarm_simulation_test.cpp
  DEPS bdpgo::sim)
bdpgo_add_test(swarm_test
  SOURCES swarm/agent_test.cpp swarm/dpgo_session_test.cpp swarm/keyframe_store_test.cpp
          swarm/membership_test.cpp swarm/messages_test.cpp
  DEPS bdpgo::swarm)
bdpgo_add_test(net_lcm_test
  SOURCES net_lcm/chunking_test.cpp net_lcm/replay_window_test.cpp net_lcm/swarm_key_test.cpp
          net_lcm/wire_codec_test.cpp
  DEPS bdpgo::net_lcm)
# Over real multicast: one ctest entry that runs the binary in a private network namespace.
add_executable(net_lcm_link_test net_lcm/lcm_link_test.cpp)
target_link_libraries(net_lcm_link_test PRIVATE bdpgo_testing bdpgo::net_lcm PkgConfig::LCM
                                                GTest::gtest_main)
bdpgo_configure_target(net_lcm_link_test)
add_test(NAME NetLcmLinkInPrivateNetns
         COMMAND ${PROJECT_SOURCE_DIR}/tests/net_lcm/in_private_netns.sh
                 $<TARGET_FILE:net_lcm_link_test>)
set_tests_properties(NetLcmLinkInPrivateNetns PROPERTIES TIMEOUT 120)
add_test(NAME AgentWritesItsStateOnSigterm
         COMMAND ${PROJECT_SOURCE_DIR}/tests/net_lcm/in_private_netns.sh
                 ${PROJECT_SOURCE_DIR}/tests/endtoend/agent_signal_test.sh $<TARGET_FILE:bdpgo>)
set_tests_properties(AgentWritesItsStateOnSigterm PROPERTIES TIMEOUT 120)

# The Agent must know nothing of the middleware (only net_lcm links LCM).
function(bdpgo_collect_link_libraries target out)
  set(seen ${${out}})
  foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(libraries ${target} ${property})
    if(NOT libraries)
      continue()
    endif()
    foreach(library IN LISTS libraries)
      # Static libraries list private dependencies as $<LINK_ONLY:x>.
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" library "${library}")
      if(library IN_LIST seen)
        continue()
      endif()
      list(APPEND seen ${library})
      if(TARGET ${library})
        get_target_property(aliased ${library} ALIASED_TARGET)
        bdpgo_collect_link_libraries(${library} seen)
        if(aliased)
          bdpgo_collect_link_libraries(${aliased} seen)
        endif()
      endif()
    endforeach()
  endforeach()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()
set(swarm_dependencies "")
bdpgo_collect_link_libraries(bdpgo_swarm swarm_dependencies)
add_test(NAME SwarmLinksNoMiddleware
         COMMAND ${CMAKE_COMMAND} -DLIBRARY=$<TARGET_FILE:bdpgo_swarm>
                 "-DDEPENDENCIES=${swarm_dependencies}"
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_no_middleware.cmake)

# docs/cli.md is the program's own --help (scripts/cli_reference.sh writes it).
add_test(NAME CliReferenceIsCurrent
         COMMAND bash -c "${PROJECT_SOURCE_DIR}/scripts/cli_reference.sh $<TARGET_FILE:bdpgo> | diff -u ${PROJECT_SOURCE_DIR}/docs/cli.md - || { echo 'docs/cli.md is stale: run scripts/cli_reference.sh build/release/apps/bdpgo/bdpgo > docs/cli.md'; exit 1; }")

# The installed package: find_package(bdpgo) from a fresh prefix builds and runs two examples.
set(example_flags "")
if(BDPGO_ENABLE_ASAN)
  set(example_flags "-DCMAKE_CXX_FLAGS=-fsanitize=address,undefined"
                    "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
endif()
add_test(NAME InstalledPackageBuildsTheExamples
         COMMAND ${PROJECT_SOURCE_DIR}/tests/package/installed_package_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${example_flags})
set_tests_properties(InstalledPackageBuildsTheExamples PROPERTIES TIMEOUT 600)
