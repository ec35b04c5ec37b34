vn_add_plugin(pilot agent pilot.cpp)
vn_conform_skip(vn_agent_pilot "it needs a drone world that observes its velocity and command, and vn-conform builds --env with its defaults; tests/plugins/agents/pilot_test.cpp flies it")
