vn_add_plugin(city env city.cpp city_world.cpp)
target_link_libraries(vn_env_city PRIVATE vn_uav)
