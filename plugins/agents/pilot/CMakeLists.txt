vn_add_plugin(pilot agent pilot.cpp)
target_link_libraries(vn_agent_pilot PRIVATE VizNav::pilots)
vn_conform_skip(vn_agent_pilot "it needs a drone world that observes its velocity and command, and vn-conform builds --env with its defaults; tests/plugins/agents/pilot_test.cpp flies it")
