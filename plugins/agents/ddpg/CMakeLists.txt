vn_add_plugin(ddpg agent ddpg.cpp)
target_link_libraries(vn_agent_ddpg PRIVATE VizNav::actor_critic)
# On the drone world's images too (64x64 RGB and depth through the paper's conv streams), and
# with one shared image encoder.
vn_conform_variant(vn_agent_ddpg ddpg_images --env neighborhood)
vn_conform_variant(vn_agent_ddpg ddpg_shared_encoder --env neighborhood --set encoder=shared)
