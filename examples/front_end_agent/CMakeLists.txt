cmake_minimum_required(VERSION 3.25)
project(bdpgo_example_front_end_agent LANGUAGES CXX)
if(NOT TARGET bdpgo::core)  # on its own: the installed package
  find_package(bdpgo 0.1 REQUIRED)
endif()
add_executable(example_front_end_agent main.cpp)
target_link_libraries(example_front_end_agent PRIVATE bdpgo::swarm)
target_compile_features(example_front_end_agent PRIVATE cxx_std_20)
