# DDPG + ER on RGB only in the city with moving cars and pedestrians (Section 6.2, Figure 10).
base: ../common.yaml
run: {name: city_ddpg_er_rgb}
env: {plugin: city, params: {depth: false}}
agent: {plugin: ddpg}
buffer: {plugin: er}
