cmake_minimum_required(VERSION 3.25)
project(bdpgo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(BDPGO_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BDPGO_BUILD_BENCHMARKS "Build the google-benchmark micro benchmarks" ON)
option(BDPGO_ENABLE_ASAN "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(BDPGO_ASSERTION_LEVEL "1" CACHE STRING "0: off, 1: cheap checks, 2: also expensive checks")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(BdpgoHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
find_package(METIS REQUIRED)
find_package(SCOTCH REQUIRED)

if(BDPGO_ENABLE_ASAN)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)
add_subdirectory(apps)
add_subdirectory(examples)

# The package: `cmake --install` puts the headers, the static libraries, the bdpgo program and
# bdpgoConfig.cmake (find_package(bdpgo) → bdpgo::core … bdpgo::net_lcm) under the prefix.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
get_property(bdpgo_modules GLOBAL PROPERTY BDPGO_MODULES)
set(bdpgo_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/bdpgo)
install(TARGETS ${bdpgo_modules} EXPORT bdpgoTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS bdpgo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/bdpgo DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT bdpgoTargets NAMESPACE bdpgo:: DESTINATION ${bdpgo_cmake_dir})
configure_package_config_file(cmake/bdpgoConfig.cmake.in
  ${PROJECT_BINARY_DIR}/bdpgoConfig.cmake INSTALL_DESTINATION ${bdpgo_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/bdpgoConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/bdpgoConfig.cmake ${PROJECT_BINARY_DIR}/bdpgoConfigVersion.cmake
              cmake/FindMETIS.cmake cmake/FindSCOTCH.cmake
        DESTINATION ${bdpgo_cmake_dir})

if(BDPGO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(BDPGO_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
