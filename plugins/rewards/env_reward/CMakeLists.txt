vn_add_plugin(env_reward reward env_reward.cpp)
