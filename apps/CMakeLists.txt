add_subdirectory(bdpgo)
