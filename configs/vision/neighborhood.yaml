# The vision benchmark in the neighbourhood: navigation that needs the camera, on worlds
# never seen in training (docs/results.md, "Vision benchmark").
#
# What changes from ../learnable/neighborhood.yaml, and why:
# - The printed 10 m ceiling (Section 6.1.3). Under ../paper/common.yaml's 12 m a blind
#   straight flight at 10.5 m clears every roof (<= 9.5 m) and reaches the destination in
#   every world tried; under 10 m the blind pilot reaches 0% at every cruise height while a
#   planner that reads the depth image finds flights. Paper as shipped elsewhere:
#   --set env.params.max_altitude=12
# - A new world every training episode, drawn from 10,000, and 100 held-out worlds for every
#   evaluation, so that what is learnt is navigation, not one memorised route. The paper's
#   one world: --set run.train_worlds=[] --set run.eval_worlds=[]
# - The guide of the ε-steps is the blind pilot (it reads the features alone, never the
#   images), at 8.5 m under the ceiling; without it: --set exploration.guide=null
# Everything else is the paper's: the 100 m route with its straight line blocked, ten 1 s
# steps, 64x64 RGB + depth, ±45° commands.
base: ../learnable/neighborhood.yaml
run:
  name: vision_neighborhood
  episodes: 5000
  train_worlds: [1, 10000]
  eval_worlds: [100001, 100100]
  eval_episodes: 100
  eval_every: 500         # learning curves on the held-out worlds
env:
  params:
    max_altitude: 10
    max_height: 12
    blocked_altitude: 9.9
exploration:
  guide: {plugin: pilot, params: {cruise_altitude: 8.5}}
