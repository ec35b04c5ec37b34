# Tests of the agent plugins and the NN toolkit they share.

# The toolkit: every layer and the multi-stream network against finite differences, Adam,
# target updates, initialisation, the threaded product, checkpoint files.
vn_add_test(nn_tests nn_layers_test.cpp nn_network_test.cpp nn_training_test.cpp)
target_link_libraries(nn_tests PRIVATE VizNav::nn)

# td3 and ddpg beyond vn-conform: Algorithm 2's targets, priorities and weights, the delayed
# actor, target smoothing, action and depth scaling, checkpoints, errors.
vn_add_test(agent_plugin_tests actor_critic_test.cpp)

# A training step allocates nothing after the first; a program of its own, as it replaces malloc.
vn_add_test(agent_no_allocation_tests no_allocation_test.cpp)

# Learning on pendulum, CI-sized, through the host's trainer.
vn_add_test(agent_learning_tests pendulum_learning_test.cpp)

# The scripted pilot through the host's trainer, and as the exploration guide.
vn_add_test(pilot_tests pilot_test.cpp)

# The running feature statistics of normalize_features, and the image_shift augmentation.
vn_add_test(feature_normalizer_tests feature_normalizer_test.cpp random_shift_test.cpp)
target_link_libraries(feature_normalizer_tests PRIVATE vn_actor_critic)
