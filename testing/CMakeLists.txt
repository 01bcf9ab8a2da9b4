add_subdirectory(cxx)
