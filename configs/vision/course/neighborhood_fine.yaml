# The timed course recipe (neighborhood_timed.yaml beside this file) with a finer control
# step: twenty steps of 0.5 s in place of ten of 1 s, the same 10 s of flight. At 8-14 m/s a
# 1 s step flies 8-14 m on one decision, about the width of a house; the learner of the timed
# recipe met an obstacle in 42% of its evaluation flights. Half the step lets it turn again
# half way, and gives twice the transitions (and updates) in the same 5000 episodes
# (docs/results.md, "A finer control step").
# The paper's ten 1 s steps: --set env.params.step_seconds=1 --set run.max_steps=10
base: neighborhood_timed.yaml
run: {name: vision_course_fine_neighborhood, max_steps: 20}
env:
  params: {step_seconds: 0.5}
