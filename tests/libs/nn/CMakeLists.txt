# The NN toolkit: every layer and the multi-stream network against finite differences,
# Adam, target updates, initialisation, the threaded product, checkpoint files.
vn_add_test(nn_tests nn_layers_test.cpp nn_network_test.cpp nn_training_test.cpp tiled_product_test.cpp)
target_link_libraries(nn_tests PRIVATE VizNav::nn)
# The toolkit's own product kernel is internal: its header lies beside its source.
target_include_directories(nn_tests PRIVATE ${PROJECT_SOURCE_DIR}/libs/nn/src)
