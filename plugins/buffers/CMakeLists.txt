add_subdirectory(er)
add_subdirectory(per)
