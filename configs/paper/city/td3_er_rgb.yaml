# TD3 + ER on RGB only in the city with moving cars and pedestrians (Section 6.2, Figure 9).
base: ../common.yaml
run: {name: city_td3_er_rgb}
env: {plugin: city, params: {depth: false}}
agent: {plugin: td3}
buffer: {plugin: er}
