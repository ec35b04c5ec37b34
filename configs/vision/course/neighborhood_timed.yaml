# The course recipe (neighborhood.yaml beside this file) with the time limit made part of
# the task: the learner there crashed less than its guide and arrived less, running out of
# its ten steps, because bootstrapping through the limit values a flight that ran out as one
# that goes on, and a memoryless policy cannot tell its last step from its first (Pardo et
# al. 2018, "Time Limits in Reinforcement Learning"). So the step count is a feature and
# the limit ends the task (docs/results.md, "Variations on the course recipe").
# The course recipe as it was: --set env.params.observe_step=false --set run.time_limit=bootstrap
base: neighborhood.yaml
run: {name: vision_course_timed_neighborhood, time_limit: terminal}
env:
  params: {observe_step: true}
