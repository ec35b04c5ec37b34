vn_add_plugin(depth_pilot agent depth_pilot.cpp)
target_link_libraries(vn_agent_depth_pilot PRIVATE VizNav::pilots)
vn_conform_skip(vn_agent_depth_pilot "it needs a drone world that observes its depth map, velocity and command, and vn-conform builds --env with its defaults; tests/plugins/agents/depth_pilot_test.cpp flies it")
