# TD3 on the features alone on the vision benchmark (configs/vision/, docs/results.md "Vision
# benchmark"): the learnable recipe as it is (1500 episodes) with the camera off and
# sfujim/TD3's batch of 256, five seeds a world. The features hold no obstacle, so this is
# what a policy reaches blind. About 3 minutes a run on one core.
name: vision_features
config: ../vision/neighborhood.yaml
seeds: [1, 2, 3, 4, 5]
set: {env.params.images: false, agent.params.batch_size: 256, run.episodes: 1500}
grid:
  config: [../vision/neighborhood.yaml, ../vision/city.yaml]
report: {last_episodes: 100, smooth: 50, band: min_max}
