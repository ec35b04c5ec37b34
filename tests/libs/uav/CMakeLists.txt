# The uav library's world pieces on their own: moving bodies, world files, the attitude
# controller in real Bullet.
vn_add_test(uav_tests uav_world_test.cpp)
target_link_libraries(uav_tests PRIVATE VizNav::uav)
