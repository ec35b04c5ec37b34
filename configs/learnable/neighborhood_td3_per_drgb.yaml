# TD3 + PER on RGB and depth in the neighbourhood, on the learnable recipe (common.yaml).
base: neighborhood.yaml
run: {name: learnable_neighborhood_td3_per_drgb}
