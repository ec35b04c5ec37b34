# The constants every experiment of the paper shares (Sections 6.1.3 and 6.2): the
# 16 files beside this one build on it with `base:` and state only what they vary —
# the world (neighborhood, city), the agent (td3, ddpg), the buffer (er, per) and the
# image (rgb, drgb).
run:
  seed: 1
  episodes: 5000          # DRGB converges after about 4000 (Section 6.2.3)
  max_steps: 10           # steps per episode (Section 6.1.3)
  learn_start: 256
  eval_episodes: 10
exploration:
  # Mostly exploring over the first 1500 episodes (Section 6.1.3, Figure 7).
  epsilon: {start: 1.0, end: 0.05, decay_episodes: 1500, schedule: linear}
  noise_sigma: 0.1
env:
  params:
    width: 64
    height: 64
    depth: true           # DRGB; the RGB experiments set false
    route_length: 100     # start to destination (Section 6.1.3)
    # Section 6.1.3 prints 10 m, but the neighbourhood's roofs reach 9.5 m and its trees 9 m:
    # under a 10 m ceiling a straight flight has no height to pass over them, and the
    # scripted pilot that flies straight at 8.5-9.8 m reaches the destination in 0 of 100
    # episodes (it hits a roof or leaves through the ceiling); at 10.5 m under a 12 m ceiling,
    # 100 of 100 (configs/pilot/neighborhood.yaml, docs/results.md).
    # Printed: --set env.params.max_altitude=10
    max_altitude: 12
    max_pitch: 0.785398   # command limits (Section 6.1.3)
    max_roll: 0.785398
    max_yaw: 0.785398
    reach_radius: 15      # the paper's γd: reached where the distance reward pays λd
    step_seconds: 1.0     # ten 1 s steps can cover the 100 m
    physics_hz: 240
agent:
  # preactivation_penalty (the agents' default 0.1) is in neither the paper nor sfujim/TD3:
  # λ·mean‖z‖² on the actor's outputs before their tanh. Without it the paper's image
  # network drives every action to a bound within a few dozen updates, where tanh′ ≈ 0 and
  # the actor stops learning (learn.csv's actor_saturation reaches 1).
  # Printed (none): --set agent.params.preactivation_penalty=0
  params: {batch_size: 64, gamma: 0.99, preactivation_penalty: 0.1}
buffer:
  params: {capacity: 100000}

# r = r_collision + r_distance + r_orient + r_step (Eq. 12), with the constants of
# Section 6.1.3. What they add up to over the paper's 10 steps: a crash at the second step
# returns about -126 (+1 - 100 collision, -20 orientation, -7 time); a flight that times out
# facing away about -240 (-100 orientation, -151 time, +10 collision), one facing the
# destination about -55; reaching it pays 200 more. So until a policy keeps its heading,
# ending an episode early pays better than flying on: judge a run by its success rate, not
# by its return alone.
# The plugins' defaults are the constants exactly as printed, except that leaving the world
# counts as a collision; four constants are read differently here, and each of the five is
# one --set away from the printed reading (as are the ceiling above and the actor's
# preactivation penalty):
rewards:
  - plugin: collision     # Eq. (8)
    # Leaving the world (above max_altitude, past the edges) pays rho as a crash does: Eq. (8)
    # names only collisions, and a free exit let TD3 learn to climb out in two steps.
    # Printed: --set rewards.0.params.out_of_bounds=false
    params: {lambda: 1, rho: -100, zeta: 2, out_of_bounds: true}
  - plugin: distance      # Eq. (9)
    # βd is printed +0.1. Then approaching pays 100·e^(0.1·D): 2.2·10⁶ at the start (100 m),
    # 448 at 15 m — it dwarfs every other term, λd = 200 for arriving included, and pays
    # less the closer the drone gets. Read as −0.1: 0.0045 at 100 m, 22 at 15 m, growing
    # towards the destination and below what arriving pays; moving away costs as much.
    # Printed: --set rewards.1.params.beta=0.1
    params: {lambda: 200, alpha: 100, beta: -0.1, gamma: 15}
  - plugin: orientation   # Eq. (10)
    # The angle: Section 4.3 says degrees, but ζo = 0.349066 is 20° in radians; in degrees
    # the cone would be 0.35° wide and e^(β1·angle) reach 10⁸. Read in radians.
    # Printed: --set rewards.2.params.unit=deg
    # β1 is printed +1: within the cone the reward then grows from 10 facing the
    # destination to 14.2 at 20° off it, paying the drone to face away. Read as −1: 10
    # facing it, 7.0 at the cone's edge; beyond it the penalty −α2·e^(β2·angle) already
    # grows with the angle, as printed.
    # Printed: --set rewards.2.params.beta1=1
    params: {alpha1: 10, beta1: -1, alpha2: 10, beta2: 0.01, zeta: 0.349066, unit: rad}
  - plugin: time_step     # Eq. (11)
    # αs is printed +10, which makes "a penalty that increases at each time step" a bonus
    # for taking longer (+23 at step 10). Read as −10: 0 at the first step, −23 at the tenth.
    # Printed: --set rewards.3.params.alpha=10
    params: {alpha: -10}
