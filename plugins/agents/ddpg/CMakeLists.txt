vn_add_plugin(ddpg agent ddpg.cpp)
target_link_libraries(vn_agent_ddpg PRIVATE vn_actor_critic)
