# The vision benchmark's neighbourhood with the course recipe: what TD3 on RGB + depth
# reached best so far (docs/results.md, "TD3 learns to see: where it stands"). What changes
# from ../neighborhood.yaml, and why, each the paper's reading one --set away:
# - Course actions (env action_mode course): an action is (turn from the destination's
#   bearing, altitude, speed), flown each step by the blind pilot's flight law, so the learner
#   chooses the way and not the quadrotor's attitude. Altitudes 7.5-9.5 m (above the trees,
#   under the ceiling), speeds 8-14 m/s. Paper: --set env.params.action_mode=absolute (the
#   learnable recipe) or delta (Eq. 7).
# - The guide tries a detour of its own each episode (pilot's detour_angle; it reads the
#   features alone, never the images), and flies whole episodes (epsilon_per: episode), half
#   of them after episode 1000: a blind detour mixed step by step with an untrained policy
#   almost never arrives. Noise 0.05 of half the range, so the guide's flights stay its own.
# - No orientation reward (Eq. 10): it pays for facing the destination, ~17 a step against a
#   detour's heading, so a detour that arrives paid less than hovering.
base: ../neighborhood.yaml
run: {name: vision_course_neighborhood}
env:
  params:
    action_mode: course
    course_altitudes: [7.5, 9.5]
    course_speeds: [8, 14]
exploration:
  epsilon: {start: 1.0, end: 0.5, decay_episodes: 1000}
  epsilon_per: episode
  noise_sigma: 0.05
  guide: {plugin: pilot, params: {cruise_altitude: 8.5, detour_angle: 0.7, detour_distance: 25}}
rewards:
  - {plugin: collision, params: {lambda: 1, rho: -100, zeta: 2, out_of_bounds: true}}
  - {plugin: distance, params: {lambda: 200, alpha: 100, beta: -0.1, gamma: 15}}
  - {plugin: orientation, weight: 0, params: {alpha1: 10, beta1: -1, alpha2: 10, beta2: 0.01, zeta: 0.349066, unit: rad}}
  - {plugin: time_step, weight: 0, params: {alpha: -10}}
  - {plugin: progress, params: {k: 1}}
