# vn_actor_critic: what the td3 and ddpg plugins share (vn/actor_critic/actor_critic.hpp),
# linked statically into each.
add_library(vn_actor_critic STATIC src/actor_critic.cpp)
add_library(VizNav::actor_critic ALIAS vn_actor_critic)
target_include_directories(vn_actor_critic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vn_actor_critic PUBLIC VizNav::nn)
set_target_properties(vn_actor_critic PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
