# The vision benchmark in the city: high-rises (15-60 m) with cars and pedestrians, a new
# city every training episode and 100 held-out cities for every evaluation (docs/results.md,
# "Vision benchmark"). No flight passes over a building, so the route follows the streets
# round the blocks its straight line crosses.
#
# What changes from ../learnable/city.yaml, and why:
# - A world per episode and held-out worlds, as in neighborhood.yaml. The paper's one world:
#   --set run.train_worlds=[] --set run.eval_worlds=[]
# - The ceiling is the printed 10 m (Section 6.1.3); the buildings are higher, so it changes
#   nothing of the task. --set env.params.max_altitude=12 for ../paper/common.yaml's.
# - The guide is the blind pilot with no waypoints: the street corner ../learnable/city.yaml
#   gives it belongs to world 1 alone. Without a guide: --set exploration.guide=null
base: ../learnable/city.yaml
run:
  name: vision_city
  episodes: 5000
  train_worlds: [1, 10000]
  eval_worlds: [100001, 100100]
  eval_episodes: 100
  eval_every: 500         # learning curves on the held-out worlds
env:
  params:
    max_altitude: 10
exploration:
  guide: {plugin: pilot, params: {cruise_altitude: 8, waypoints: []}}
