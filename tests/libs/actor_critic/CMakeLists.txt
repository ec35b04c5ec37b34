# The running feature statistics of normalize_features, and the image_shift augmentation.
vn_add_test(actor_critic_tests feature_normalizer_test.cpp random_shift_test.cpp)
target_link_libraries(actor_critic_tests PRIVATE VizNav::actor_critic)
