add_subdirectory(pendulum)
