add_subdirectory(random)
add_subdirectory(td3)
add_subdirectory(ddpg)
add_subdirectory(pilot)
