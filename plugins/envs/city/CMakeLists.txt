vn_add_plugin(city env city.cpp city_world.cpp)
target_link_libraries(vn_env_city PRIVATE VizNav::uav)
# The traffic varies with the episode seed unless vary_traffic=false: checked both ways.
vn_conform_variant(vn_env_city city_fixed_traffic --set vary_traffic=false --deterministic)
