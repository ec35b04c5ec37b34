# Pendulum with the random agent: the host's throughput reference (bench/) and a base
# for agent configs on pendulum.
run:
  name: pendulum
  seed: 1
  episodes: 100
  max_steps: 200
  learn_start: 1000
  discount: 0.99
exploration:
  epsilon: {start: 1.0, end: 0.0, decay_episodes: 50, schedule: step}
  noise_sigma: 0.1
env: {plugin: pendulum}
agent: {plugin: aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa}
buffer: {plugin: er, params: {capacity: 100000}}
rewards:
  - {plugin: env_reward}
#--set run.name=pendulum_b
#--set rewards={plugin: env_reward, name: env, weight: 0.5}
