# Helpers shared by every module, test and app, so warnings and include paths stay uniform.

set(BDPGO_WARNING_FLAGS -Wall -Wextra -Wpedantic -Wshadow)

# Applies the project's warnings and assertion level to a target of ours (never to imported ones),
# and in the ASan build gives an executable LeakSanitizer's list of the libraries' leaks.
function(bdpgo_configure_target target)
  target_compile_options(${target} PRIVATE ${BDPGO_WARNING_FLAGS})
  target_compile_definitions(${target} PUBLIC BDPGO_ASSERTION_LEVEL=${BDPGO_ASSERTION_LEVEL})
  get_target_property(type ${target} TYPE)
  if(BDPGO_ENABLE_ASAN AND type STREQUAL "EXECUTABLE")
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/cmake/lsan_suppressions.cpp)
  endif()
endfunction()

# bdpgo_add_module(name SOURCES ... DEPS ...): the library bdpgo_<name> with alias bdpgo::<name>.
function(bdpgo_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(bdpgo_${name} ${ARG_SOURCES})
  add_library(bdpgo::${name} ALIAS bdpgo_${name})
  target_include_directories(bdpgo_${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(bdpgo_${name} PUBLIC ${ARG_DEPS})
  target_compile_features(bdpgo_${name} PUBLIC cxx_std_20)
  # Installed as bdpgo::<name> too (the top-level CMakeLists.txt exports the set).
  set_target_properties(bdpgo_${name} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY BDPGO_MODULES bdpgo_${name})
  bdpgo_configure_target(bdpgo_${name})
endfunction()

# bdpgo_add_test(name SOURCES ... DEPS ...): one GoogleTest executable, each TEST registered with ctest.
function(bdpgo_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE bdpgo_testing ${ARG_DEPS} GTest::gtest_main GTest::gmock)
  bdpgo_configure_target(${name})
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60
    # GTEST_SKIP (a test that needs ../shared/datasets where it is absent) counts as skipped.
    PROPERTIES ENVIRONMENT "BDPGO_BINARY=$<TARGET_FILE:bdpgo>"
               SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()
