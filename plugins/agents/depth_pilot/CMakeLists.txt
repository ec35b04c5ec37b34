vn_add_plugin(depth_pilot agent depth_pilot.cpp)
target_link_libraries(vn_agent_depth_pilot PRIVATE VizNav::pilots)
vn_conform_skip(vn_agent_depth_pilot "it keeps a map of what it has seen through an episode, so its action is not a function of the observation alone (Agent.DeterministicPolicy), and the probes' positions of 1e6 m ask for a map larger than it makes; tests/plugins/agents/depth_pilot_test.cpp flies it")
