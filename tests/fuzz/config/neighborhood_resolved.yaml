# The resolved config of this run: every value, defaults included. vnhost run FILE repeats it.
run:
  name: neighborhood_td3_per_drgb
  output: runs
  seed: 1
  episodes: 2
  total_steps: 0
  max_steps: 3
  learn_start: 4
  train_freq: 1
  gradient_steps: 1
  eval_episodes: 1
  eval_every: 0
  discount: 0.99
  checkpoint_every: 100
  trajectories: 20
  video_every: 0
  on_non_finite: error
exploration:
  noise_sigma: 0.1
  random_scale: 1.0
  epsilon:
    start: 1.0
    end: 0.05
    decay_episodes: 1500
    schedule: linear
env:
  plugin: neighborhood
  params:
    action_mode: delta
    altitude: 5.0
    angular_drag: 0.01
    attitude_damping: 0.9
    attitude_frequency: 15.0
    block: 50.0
    depth: true
    depth_max: 100.0
    fov: 90.0
    frame: [0.47, 0.47, 0.11]
    height: 64
    house_probability: 0.85
    images: true
    linear_drag: 0.3
    mass: 1.0
    max_altitude: 12.0
    max_pitch: 0.785398
    max_roll: 0.785398
    max_yaw: 0.785398
    observe_command: false
    observe_velocity: false
    physics_hz: 240.0
    reach_radius: 15.0
    road_width: 8.0
    route_length: 100.0
    save_world: ""
    size: 200.0
    start_jitter: 0.0
    step_seconds: 1.0
    thrust_to_weight: 1.7
    trees: 3.0
    width: 64
    world_file: ""
    world_seed: 1
    yaw_damping: 1.0
    yaw_frequency: 6.0
agent:
  plugin: td3
  params:
    actor_images: true
    actor_lr: 0.0003
    batch_size: 2
    conv: [[32, 8, 4], [64, 4, 2], [64, 3, 1], [64, 3, 1]]
    critic_lr: 0.0003
    encoder: separate
    encoder_features: 50
    feature_fc: []
    gamma: 0.99
    hidden: [256, 256]
    image_fc: [256, 256, 256]
    image_shift: 0
    noise_clip: 0.5
    normalize_features: false
    policy_freq: 2
    policy_noise: 0.2
    preactivation_penalty: 0.1
    tau: 0.005
    threads: 1
buffer:
  plugin: per
  params:
    alpha: 0.6
    beta0: 0.4
    beta_steps: 100000
    capacity: 100
    epsilon: 1e-06
rewards:
  - plugin: collision
    params:
      lambda: 1.0
      out_of_bounds: true
      rho: -100.0
      zeta: 2.0
    name: collision
    weight: 1.0
  - plugin: distance
    params:
      alpha: 100.0
      beta: -0.1
      gamma: 15.0
      lambda: 200.0
    name: distance
    weight: 1.0
  - plugin: orientation
    params:
      alpha1: 10.0
      alpha2: 10.0
      beta1: -1.0
      beta2: 0.01
      unit: rad
      zeta: 0.349066
    name: orientation
    weight: 1.0
  - plugin: time_step
    params:
      alpha: -10.0
    name: time_step
    weight: 1.0
#--set env.params.width=32
#--set rewards.1.weight=0.5
#--set exploration.guide={plugin: pilot}
