# What the td3 and ddpg plugins share (actor_critic.hpp), linked into each.
add_library(vn_actor_critic STATIC actor_critic.cpp)
target_include_directories(vn_actor_critic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vn_actor_critic PUBLIC VizNav::nn)
set_target_properties(vn_actor_critic PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
