# The timed course recipe (neighborhood_timed.yaml beside this file) in the city: the same
# changes from ../city.yaml as that recipe makes from ../neighborhood.yaml, each for the
# reason given there (a config has one base, so they are written again here):
# - course actions within 7.5-9.5 m and 8-14 m/s (the cars and pedestrians are lower, the
#   buildings higher: the way is round the blocks, not over them);
# - the guide flies whole episodes with a detour of its own (it reads the features alone),
#   ε from 1 to 0.5 over 1000 episodes, noise 0.05;
# - no orientation reward (Eq. 10), the progress term on;
# - the step count observed and the time limit the end of the task.
# The paper's readings are one --set away as listed in those files.
base: ../city.yaml
run: {name: vision_course_timed_city, time_limit: terminal}
env:
  params:
    action_mode: course
    course_altitudes: [7.5, 9.5]
    course_speeds: [8, 14]
    observe_step: true
exploration:
  epsilon: {start: 1.0, end: 0.5, decay_episodes: 1000}
  epsilon_per: episode
  noise_sigma: 0.05
  guide: {plugin: pilot, params: {cruise_altitude: 8.5, waypoints: [], detour_angle: 0.7, detour_distance: 25}}
rewards:
  - {plugin: collision, params: {lambda: 1, rho: -100, zeta: 2, out_of_bounds: true}}
  - {plugin: distance, params: {lambda: 200, alpha: 100, beta: -0.1, gamma: 15}}
  - {plugin: orientation, weight: 0, params: {alpha1: 10, beta1: -1, alpha2: 10, beta2: 0.01, zeta: 0.349066, unit: rad}}
  - {plugin: time_step, weight: 0, params: {alpha: -10}}
  - {plugin: progress, params: {k: 1}}
