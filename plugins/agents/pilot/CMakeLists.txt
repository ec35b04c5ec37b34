vn_add_plugin(pilot agent pilot.cpp)
target_link_libraries(vn_agent_pilot PRIVATE VizNav::pilots)
# It reads the drone's velocity and command, which the neighbourhood observes when asked.
vn_conform(vn_agent_pilot --fixed-policy --env neighborhood --env-set observe_velocity=true --env-set observe_command=true)
