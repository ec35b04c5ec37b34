add_subdirectory(er)
