# The quickstart (make run): TD3 with prioritised replay learns to fly 100 m through the
# neighbourhood to its destination, on the learnable recipe (configs/learnable/common.yaml),
# on the features alone (no camera), which learn in one to two minutes on two cores. The same
# recipe on the camera's RGB and depth takes 10-14 minutes a run, two at a time:
# configs/sweeps/learnable_neighborhood.yaml, docs/results.md.
base: learnable/neighborhood_td3_per_drgb.yaml
run:
  name: quickstart
  # 1500: after 1000 episodes seeds 1-5 reached 100, 100, 100, 50, 100% of the eval flights
  # (seed 4 still learning: its flights ran out of steps short of the destination, none
  # crashed); after 1500, 100, 100, 95, 100, 100% (docs/results.md, "The quickstart over seeds").
  episodes: 1500
  eval_episodes: 20
env:
  params: {images: false}
agent:
  # sfujim/TD3's batch (the paper's 64 is for its image network): with 64 on features, 2 of
  # 3 seeds reach the destination in every eval episode after 1000 episodes; with 256, 3 of 3.
  params: {batch_size: 256}
