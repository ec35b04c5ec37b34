# TD3 + ER on RGB and depth (DRGB) in the city with moving cars and pedestrians (Section 6.2, Figure 9).
base: ../common.yaml
run: {name: city_td3_er_drgb}
env: {plugin: city}
agent: {plugin: td3}
buffer: {plugin: er}
