# The fine recipe (neighborhood_fine.yaml beside this file) with the control step halved
# again: forty steps of 0.25 s, the same 10 s of flight. At 8-14 m/s a 0.5 s step still flies
# 4-7 m on one decision; a quarter second lets the learner turn again before a gap closes,
# and gives twice the transitions and updates again in the same 5000 episodes (docs/results.md,
# "A finer control step"). The buffer's 100,000 transitions then hold the last ~3000 episodes.
# The paper's ten 1 s steps: --set env.params.step_seconds=1 --set run.max_steps=10
base: neighborhood_fine.yaml
run: {name: vision_course_finer_neighborhood, max_steps: 40}
env:
  params: {step_seconds: 0.25}
