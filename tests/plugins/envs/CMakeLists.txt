vn_add_test(env_plugin_tests pendulum_test.cpp)

# The drone worlds: the uav library on its own, the neighborhood env flown on the test
# worlds in worlds/, its camera, its generated neighbourhood and its shipped config.
vn_add_test(drone_env_tests
  uav_world_test.cpp drone_flight_test.cpp drone_camera_test.cpp neighborhood_test.cpp neighborhood_config_test.cpp)
target_link_libraries(drone_env_tests PRIVATE vn_uav)
target_compile_definitions(drone_env_tests PRIVATE VN_TEST_WORLDS="${CMAKE_CURRENT_SOURCE_DIR}/worlds")
