# TD3 + PER on RGB and depth in the city, on the learnable recipe (common.yaml).
base: city.yaml
run: {name: learnable_city_td3_per_drgb}
