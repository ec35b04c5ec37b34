# TD3 on Pendulum with rl-baselines3-zoo's hyperparameters for Pendulum-v1: 20,000 steps,
# the first 10,000 random (the zoo's learning_starts), then one update per step; γ 0.98,
# Adam lr 1e-3, 400-300 networks, Gaussian exploration σ 0.1 of half the action range.
# The zoo reports -152 ± 90 for TD3; the run ends with 10 deterministic episodes
# (eval_return_mean in summary.json).
run:
  name: pendulu\_td3
  seed: 1
  episodes: 0
  total_steps: 20000
  max_steps: 200          # Pendulum-v1's time limit: a truncation, bootstrapped through
  learn_start: 10000
  eval_episodes: 10
exploration:
  # ε = 1 for the first 50 episodes (10,000 steps of uniform actions), then the policy.
  epsilon: {start: 1.0, end: 0.0, decay_episodes: 50, schedule: step}
  noise_sigma: 0.1
env: {plugin: pendulum}
agent:
  plugin: td3
  params: {batch_size: 256, gamma: 0.98, actor_lr: 1.0e-3, critic_lr: 1.0e-3, hidden: [400, 300]}
buffer: {plugin: er, params: {capacity: 200000}}
rewards:
  - {plugin: env_reward}
#--set agent.params.gamma=0.9
#--set rewards.0.weight=2
#--set exploration.epsilon.schedule=linear
