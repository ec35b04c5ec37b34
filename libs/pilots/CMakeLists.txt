# vn_pilots: what the scripted drone agents share (pilot, depth_pilot), header-only: the
# features they read found by name, the action mode, angle wrapping, and the blind pilot's
# flight law (which vn_uav flies action_mode course with).
add_library(vn_pilots INTERFACE)
add_library(VizNav::pilots ALIAS vn_pilots)
target_include_directories(vn_pilots INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vn_pilots INTERFACE VizNav::plugin_api)
