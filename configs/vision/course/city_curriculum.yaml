# The timed city recipe (city_timed.yaml beside this file) with a curriculum on the route:
# training flies 40 m routes first, then 70 m, then the task's 100 m, each stage once a
# window of 100 training episodes reaches its destination 40% of the time (run.curriculum,
# docs/config.md "A curriculum"); evaluation always flies 100 m, on 100 held-out cities.
# Half the training episodes are the blind guide's (ε ends at 0.5), which arrives in 16% of
# 40 m cities: 40% asks about 65% of the learner's own flights. At 50% (about 85% of its
# own) seed 1 took 1500 episodes to leave 40 m and 2800 to leave 70 m, which left 700 at
# 100 m (docs/results.md, "A curriculum on the route").
# On 100 m routes from the first episode the recipe reaches 0%: its blind guide arrives in
# 7% of the cities, so there are few flights that arrive to learn from; on 40 m routes TD3
# learns the city from the camera (city_small.yaml: 52, 68, 70%). The control step is the
# neighbourhood's finer 0.5 s (twenty steps, the same 10 s of flight) and the images the
# small setting's 32x32, for speed. The paper's reading, the task from the first episode:
# --set 'run.curriculum=[]'
# Courses fly up to 18 m/s, the speed the scripted depth baseline plans for, where the
# timed recipe's stop at 14: at 14 m/s the learner's arrivals took 17-20 of the 20 steps,
# and given 30 steps its policy arrived in 73% of validation cities, not 39%: the 10 s, not
# the way, was what it ran out of (docs/results.md, "The city's 10 s"). The recipe before:
# --set 'env.params.course_speeds=[8,14]'
# TD3 updates its actor and targets every step (Algorithm 2's d = 1), where the paper's d = 2
# waits for every second critic update: in 5000 episodes the city's learner is short of
# updates, not of critic accuracy (every seed was still rising at the end), and DDPG, which
# updates its actor every step, was above TD3 at each of five seeds. Chosen on the validation
# cities (47, 51, 46% at seeds 1-3 against 44, 47, 45%); on the held-out cities d = 1 reaches
# 51.0% over seeds 1-5 where d = 2 reached 43.4% (docs/results.md, "The city recipe at the bar").
# The paper's d: --set agent.params.policy_freq=2
base: city_timed.yaml
run:
  name: vision_course_curriculum_city
  max_steps: 20
  curriculum: [0, 0.5, 1]
  curriculum_window: 100
  curriculum_promote: 0.4
env:
  params: {step_seconds: 0.5, width: 32, height: 32, easiest_route: 40, course_speeds: [8, 18]}
agent:
  params: {conv: [[32, 4, 2], [64, 3, 2], [64, 3, 1]], image_shift: 2, policy_freq: 1}
