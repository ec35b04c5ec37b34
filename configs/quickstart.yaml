# The quickstart (make run): a random agent swinging Gymnasium's pendulum, end to end
# through the same host, plugins and outputs as a drone run. Change `agent:` to learn.
run:
  name: quickstart
  seed: 1
  episodes: 50
  max_steps: 200          # Gymnasium's Pendulum-v1 time limit
  learn_start: 1000
  eval_episodes: 5
exploration:
  epsilon: {start: 1.0, end: 0.05, decay_episodes: 40, schedule: linear}
  noise_sigma: 0.1
env: {plugin: pendulum}
agent: {plugin: random}
buffer: {plugin: er, params: {capacity: 100000}}
rewards:
  - {plugin: env_reward, weight: 1.0}
