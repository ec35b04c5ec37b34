# TD3 + PER on RGB and depth in the city, on the learnable recipe (common.yaml). The guide
# flies the street as configs/pilot/city.yaml does.
base: common.yaml
run: {name: learnable_city_td3_per_drgb}
env: {plugin: city}
agent: {plugin: td3}
buffer: {plugin: per, params: {alpha: 0.6, beta0: 0.4}}
exploration:
  guide: {plugin: pilot, params: {waypoints: [50, 3], cruise_altitude: 8}}
