# Small complete programs that use bdpgo as a library. They build with the project (against the
# in-tree targets), and each folder is also a project of its own against the installed package:
#   cmake -S examples/solve_dgs -B build-example -DCMAKE_PREFIX_PATH=/usr/local && cmake --build build-example
add_subdirectory(front_end_agent)
add_subdirectory(partition_g2o)
add_subdirectory(solve_dgs)
foreach(example front_end_agent partition_g2o solve_dgs)
  bdpgo_configure_target(example_${example})
endforeach()
