vn_add_plugin(td3 agent td3.cpp)
target_link_libraries(vn_agent_td3 PRIVATE vn_actor_critic)
