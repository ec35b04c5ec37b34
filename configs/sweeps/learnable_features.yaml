# The drone learns, on the features alone (docs/results.md): TD3 + PER in the neighbourhood
# and the city on the learnable recipe, the camera off and sfujim/TD3's batch of 256, five
# seeds. About a minute a run on one core of a 2-core machine.
name: learnable_features
config: ../learnable/neighborhood_td3_per_drgb.yaml
seeds: [1, 2, 3, 4, 5]
set: {env.params.images: false, agent.params.batch_size: 256}
grid:
  config: [../learnable/neighborhood_td3_per_drgb.yaml, ../learnable/city_td3_per_drgb.yaml]
report: {last_episodes: 100, smooth: 50, band: min_max}
