# The NN toolkit: every layer and the multi-stream network against finite differences,
# Adam, target updates, initialisation, the threaded product, checkpoint files.
vn_add_test(nn_tests nn_layers_test.cpp nn_network_test.cpp nn_training_test.cpp)
target_link_libraries(nn_tests PRIVATE VizNav::nn)
