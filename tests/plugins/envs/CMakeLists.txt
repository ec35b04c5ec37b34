vn_add_test(env_plugin_tests pendulum_test.cpp)

# The drone worlds: the neighborhood env flown on the test worlds in worlds/, its camera,
# its generated neighbourhood and its shipped config, and a world per episode in both.
vn_add_test(drone_env_tests
  drone_flight_test.cpp drone_camera_test.cpp neighborhood_test.cpp neighborhood_config_test.cpp
  world_per_episode_test.cpp)
target_link_libraries(drone_env_tests PRIVATE VizNav::uav)
target_compile_definitions(drone_env_tests PRIVATE VN_TEST_WORLDS="${CMAKE_CURRENT_SOURCE_DIR}/worlds")

# The city env (its generated city, seeded traffic, collisions with cars, traffic in the
# camera) and the drone worlds' top-down map.
vn_add_test(city_env_tests city_test.cpp top_down_map_test.cpp)
target_link_libraries(city_env_tests PRIVATE VizNav::uav)
target_compile_definitions(city_env_tests PRIVATE VN_TEST_WORLDS="${CMAKE_CURRENT_SOURCE_DIR}/worlds")
