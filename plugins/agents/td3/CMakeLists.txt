vn_add_plugin(td3 agent td3.cpp)
target_link_libraries(vn_agent_td3 PRIVATE VizNav::actor_critic)
# On the drone world's images too (64x64 RGB and depth through the paper's conv streams), and
# with one shared image encoder.
vn_conform_variant(vn_agent_td3 td3_images --env neighborhood)
vn_conform_variant(vn_agent_td3 td3_shared_encoder --env neighborhood --set encoder=shared)
