# The small vision setting (neighborhood_small.yaml beside this file) in the city: the timed
# city recipe (city_timed.yaml) on 40 m routes, 24 steps of 0.25 s, 32x32 images, 1000
# episodes, 50 held-out cities (a config has one base, so the changes are written again).
# On its 100 m routes the city recipe learns nothing (0%); here TD3 on RGB + depth reaches
# 52, 68, 70% at seeds 1-3 (docs/results.md, "A small vision setting"): what the city lacks
# at 100 m is flights that arrive to learn from, which a curriculum on the route would give.
base: city_timed.yaml
run:
  name: vision_course_small_city
  episodes: 1000
  max_steps: 24
  eval_every: 100
  eval_episodes: 50
  eval_worlds: [100001, 100050]
env:
  params: {route_length: 40, width: 32, height: 32, step_seconds: 0.25}
agent:
  params: {conv: [[32, 4, 2], [64, 3, 2], [64, 3, 1]], image_shift: 2}
exploration:
  epsilon: {start: 1.0, end: 0.5, decay_episodes: 300}
