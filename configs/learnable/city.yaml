# The learnable recipe (common.yaml) in the dynamic city: TD3 + PER on RGB and depth, as
# neighborhood.yaml. The guide flies the street as configs/pilot/city.yaml does.
base: common.yaml
run: {name: learnable_city}
env: {plugin: city}
agent: {plugin: td3}
buffer: {plugin: per}
exploration:
  guide: {plugin: pilot, params: {waypoints: [50, 3], cruise_altitude: 8}}
