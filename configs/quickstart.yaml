# The quickstart (make run): TD3 with prioritised replay learning to fly 100 m through the
# neighbourhood on RGB and depth — the paper's best experiment (configs/paper/), cut to
# about a minute on two cores. 200 episodes is far from the paper's 5000: expect the drone
# to crash often; the point is the whole path, from camera to learning curve, and where its
# outputs go. configs/pendulum_td3.yaml shows an agent that learns in a few minutes.
base: paper/neighborhood/td3_per_drgb.yaml
run:
  name: quickstart
  episodes: 200
  learn_start: 128
  eval_episodes: 5
exploration:
  epsilon: {decay_episodes: 150}
