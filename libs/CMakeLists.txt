# The libraries plugins share, each linked statically into the plugins that use it, and
# each of one shape: include/vn/<name>/, src/, namespace vn::<name>, target VizNav::<name>.
# nn (the NN toolkit, installed with the SDK), actor_critic (what td3 and ddpg share) and
# uav (the drone simulation under the drone worlds), pilots (what the scripted drone agents
# share, and the flight law uav flies a course's actions with).
add_subdirectory(nn)
add_subdirectory(actor_critic)
add_subdirectory(pilots)
add_subdirectory(uav)
