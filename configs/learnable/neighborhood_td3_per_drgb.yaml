# TD3 + PER on RGB and depth in the neighbourhood, on the learnable recipe (common.yaml).
base: common.yaml
run: {name: learnable_neighborhood_td3_per_drgb}
env: {plugin: neighborhood}
agent: {plugin: td3}
buffer: {plugin: per, params: {alpha: 0.6, beta0: 0.4}}
