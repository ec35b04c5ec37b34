# The vision benchmark made small enough for a test (tests/e2e/vision_learning_test.cpp):
# the 0.25 s recipe (neighborhood_finer.yaml beside this file) on 40 m routes, 32x32 images,
# 1000 episodes, 50 held-out worlds. The straight line is still blocked under the 10 m
# ceiling, so flying straight arrives only where the house in the way stands within the
# 15 m reach of the destination. Measured on held-out worlds 100001-100050 (docs/results.md,
# "A small vision setting"): the blind pilot 8%, its detour guide 14%, random 0%; TD3 on
# RGB + depth 70% at seed 1, in five minutes on one core.
# - 40 m routes: one house to fly round, not three; 24 steps of 0.25 s, 6 s of flight.
# - 32x32 images, with conv layers for that size (the benchmark's 8x8 stride-4 first layer
#   leaves nothing of 32 pixels by the third), and the image shift halved with the image.
# - ε from 1 to 0.5 over 300 episodes (the benchmark's 1000 is its whole run here).
# The benchmark's sizes: --set env.params.route_length=100 --set env.params.width=64 ...
base: neighborhood_finer.yaml
run:
  name: vision_course_small_neighborhood
  episodes: 1000
  max_steps: 24
  eval_every: 100
  eval_episodes: 50
  eval_worlds: [100001, 100050]
env:
  params: {route_length: 40, width: 32, height: 32}
agent:
  params: {conv: [[32, 4, 2], [64, 3, 2], [64, 3, 1]], image_shift: 2}
exploration:
  epsilon: {start: 1.0, end: 0.5, decay_episodes: 300}
