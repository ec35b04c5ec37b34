# Tests of the agent plugins (their libraries' own tests are under tests/libs/).

# td3 and ddpg beyond vn-conform: Algorithm 2's targets, priorities and weights, the delayed
# actor, target smoothing, action and depth scaling, checkpoints, errors.
vn_add_test(agent_plugin_tests actor_critic_test.cpp)

# A training step allocates nothing after the first; a program of its own, as it replaces malloc.
vn_add_test(agent_no_allocation_tests no_allocation_test.cpp)

# Learning on pendulum, CI-sized, through the host's trainer.
vn_add_test(agent_learning_tests pendulum_learning_test.cpp)

# The scripted pilot through the host's trainer, and as the exploration guide; the scripted
# depth baseline on the vision benchmark's held-out worlds.
vn_add_test(pilot_tests pilot_test.cpp depth_pilot_test.cpp)

