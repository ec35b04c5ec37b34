# TD3 + PER on RGB only in the city with moving cars and pedestrians (Section 6.2, Figure 9).
base: ../common.yaml
run: {name: city_td3_per_rgb}
env: {plugin: city, params: {depth: false}}
agent: {plugin: td3}
buffer: {plugin: per, params: {alpha: 0.6, beta0: 0.4}}
