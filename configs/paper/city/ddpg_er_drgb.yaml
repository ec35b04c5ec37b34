# DDPG + ER on RGB and depth (DRGB) in the city with moving cars and pedestrians (Section 6.2, Figure 10).
base: ../common.yaml
run: {name: city_ddpg_er_drgb}
env: {plugin: city}
agent: {plugin: ddpg}
buffer: {plugin: er}
