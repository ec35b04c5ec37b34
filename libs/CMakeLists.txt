# The libraries plugins share, each linked statically into the plugins that use it:
# nn (the NN toolkit, installed with the SDK as VizNav::nn), actor_critic (what td3 and
# ddpg share) and uav (the drone simulation under the drone worlds).
add_subdirectory(nn)
add_subdirectory(actor_critic)
add_subdirectory(uav)
