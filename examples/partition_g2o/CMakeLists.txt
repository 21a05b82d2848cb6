cmake_minimum_required(VERSION 3.25)
project(bdpgo_example_partition_g2o LANGUAGES CXX)
if(NOT TARGET bdpgo::core)  # on its own: the installed package
  find_package(bdpgo 0.1 REQUIRED)
endif()
add_executable(example_partition_g2o main.cpp)
target_link_libraries(example_partition_g2o PRIVATE bdpgo::io bdpgo::partition)
target_compile_features(example_partition_g2o PRIVATE cxx_std_20)
