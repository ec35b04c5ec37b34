# The recipe under which TD3 learns to reach the destination, on the paper's constants
# (../paper/common.yaml: network, worlds, 10 steps of 1 s, the four reward terms as read
# there). Each change below is a config value; the paper's reading is the --set beside it.
# docs/results.md has the measurements behind each.
base: ../paper/common.yaml
run:
  # On RGB and depth two seeds of three reach the destination in every eval episode after
  # 1000 episodes and the third in half; it learns from about episode 800 (docs/results.md).
  episodes: 1500
  checkpoint_every: 100
  eval_episodes: 20
env:
  params:
    # A memoryless policy cannot know the command its delta is added to, nor its velocity
    # (Eq. 5 has neither): the state is not Markov. Observe both, and let an action be the
    # command itself. Paper: --set env.params.action_mode=delta
    #   --set env.params.observe_velocity=false --set env.params.observe_command=false
    action_mode: absolute
    observe_velocity: true
    observe_command: true
    # Each episode starts within 5 m of the world's start, so the policy must fly from where it
    # is rather than replay one memorised path. Paper (a fixed start): --set env.params.start_jitter=0
    start_jitter: 5
agent:
  params:
    # The paper's batch of 64 stays (its image network); the features-only runs use
    # sfujim/TD3's 256 (configs/quickstart.yaml).
    # Positions near 100 m beside quaternion parts under 1: scaled by running statistics.
    # Paper (raw features): --set agent.params.normalize_features=false
    normalize_features: true
    # On RGB and depth the paper's separate conv streams (Figure 5) never learnt here: an
    # actor on the features alone with image critics failed as well, so the fault is in the
    # image critics. One image encoder trained by the critics and read by the actor without
    # its gradient (DrQ-v2, SAC-AE), with DrQ's random shift of the sampled images (±4 px),
    # learns, and updates 3x faster. Neither changes a run on the features alone.
    # Paper: --set agent.params.encoder=separate --set agent.params.image_shift=0
    encoder: shared
    image_shift: 4
exploration:
  # A uniform random command held for 1 s throws the drone into the ground: random flights
  # last 2.8 steps and 0.07% of their transitions come within 30 m of the destination, so
  # nothing in the buffer shows what arriving pays; with uniform or Gaussian exploration
  # alone TD3 learns to hover safely and never arrives. An ε-step takes the scripted pilot's
  # action instead (plugins/agents/pilot): the first 300 episodes hold flights that arrive,
  # crash and in between; after that one step in ten stays the pilot's (on the camera,
  # with none TD3's eval policy hovered), and the policy evaluated is TD3's alone.
  # Paper: --set exploration.guide=null --set exploration.epsilon.end=0.05
  #   --set exploration.epsilon.decay_episodes=1500
  epsilon: {start: 1.0, end: 0.1, decay_episodes: 300}
  noise_sigma: 0.1
  guide: {plugin: pilot}
# Rewards: the paper's four terms as read in ../paper/common.yaml, with time_step off and
# progress added (k per metre gained; potential-based, so it leaves the optimal policy as it
# was: Ng et al. 1999). Measured returns (docs/results.md): a flight that arrives about +285
# (+85 progress, +200 on arrival; the orientation term is negative while the nose is down
# at speed), a policy that hovers facing the destination +105 to +122, a crash at step 2
# about -107. With time_step at its paper weight a full 10-step flight costs -151 more than
# a crash at step 2 does: dying early paid. Paper: --set rewards.3.weight=1 --set rewards.4.weight=0
# (A list replaces its base's whole, so the four terms are repeated with their params.)
rewards:
  - {plugin: collision, params: {lambda: 1, rho: -100, zeta: 2, out_of_bounds: true}}
  - {plugin: distance, params: {lambda: 200, alpha: 100, beta: -0.1, gamma: 15}}
  - {plugin: orientation, params: {alpha1: 10, beta1: -1, alpha2: 10, beta2: 0.01, zeta: 0.349066, unit: rad}}
  - {plugin: time_step, weight: 0, params: {alpha: -10}}
  - {plugin: progress, params: {k: 1}}
