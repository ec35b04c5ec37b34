add_subdirectory(pendulum)
add_subdirectory(neighborhood)
add_subdirectory(city)
