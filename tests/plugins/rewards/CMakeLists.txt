# Tests of the reward-term plugins.
vn_add_test(reward_plugin_tests paper_reward_terms_test.cpp)
