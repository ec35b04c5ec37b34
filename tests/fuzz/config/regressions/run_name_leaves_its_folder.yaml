run:
  name: ".."
  output: runs
env: {plugin: pendulum}
agent: {plugin: random}
buffer: {plugin: er}
rewards:
  - {plugin: env_reward}
#--set run.name=../../escaped
