# The run whose checkpoint.bin files seed tests/fuzz/checkpoint/, and the agent and buffer
# fuzz_checkpoint reads every input into: td3 + er as written, ddpg + per with
#   --set agent.plugin=ddpg --set buffer.plugin=per
# Small on purpose: a seed of a few KB, with learned networks, Adam moments and a buffer
# that has wrapped around.
run: {name: fuzz_checkpoint, seed: 1, episodes: 3, max_steps: 20, learn_start: 16}
exploration:
  epsilon: {start: 1.0, end: 0.0, decay_episodes: 2, schedule: step}
env: {plugin: pendulum}
agent: {plugin: td3, params: {hidden: [4], batch_size: 8}}
buffer: {plugin: er, params: {capacity: 48}}
rewards:
  - {plugin: env_reward}
