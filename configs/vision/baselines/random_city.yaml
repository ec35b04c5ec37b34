# Uniform random actions on the city vision benchmark: 100 episodes on its held-out worlds.
base: city.yaml
run: {name: random_city}
agent: {plugin: random}
