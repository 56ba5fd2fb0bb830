add_subdirectory(volfuse)
