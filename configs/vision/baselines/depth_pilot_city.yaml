# The scripted depth baseline (plugins/agents/depth_pilot) on the city vision benchmark: it
# maps what the depth image shows, plans round it and picks the command whose simulated
# step does best. It reads the depth image and the features alone (no map, no world, no
# physics queries). 100 episodes on the held-out worlds; it learns nothing.
base: city.yaml
run: {name: depth_pilot_city}
agent: {plugin: depth_pilot}
