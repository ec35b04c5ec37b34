# Uniform random actions on the neighborhood vision benchmark: 100 episodes on its held-out worlds.
base: neighborhood.yaml
run: {name: random_neighborhood}
agent: {plugin: random}
