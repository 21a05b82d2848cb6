cmake_minimum_required(VERSION 3.25)
project(bdpgo_example_solve_dgs LANGUAGES CXX)
if(NOT TARGET bdpgo::core)  # on its own: the installed package
  find_package(bdpgo 0.1 REQUIRED)
endif()
add_executable(example_solve_dgs main.cpp)
target_link_libraries(example_solve_dgs PRIVATE bdpgo::io bdpgo::solver)
target_compile_features(example_solve_dgs PRIVATE cxx_std_20)
