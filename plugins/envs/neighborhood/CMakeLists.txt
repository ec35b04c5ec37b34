vn_add_plugin(neighborhood env neighborhood.cpp neighborhood_world.cpp)
target_link_libraries(vn_env_neighborhood PRIVATE VizNav::uav)
# The start is fixed unless start_jitter > 0: checked both ways.
vn_conform(vn_env_neighborhood --deterministic)
vn_conform_variant(vn_env_neighborhood neighborhood_jitter --set start_jitter=2)
