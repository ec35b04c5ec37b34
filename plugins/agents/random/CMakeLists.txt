vn_add_plugin(random agent random.cpp)
# Not a learning agent: its policy draws afresh each call and learn() does nothing.
vn_conform(vn_agent_random --fixed-policy --random-policy)
