# DDPG + ER on RGB and depth (DRGB) in the static neighbourhood (Section 6.2, Figure 10).
base: ../common.yaml
run: {name: neighborhood_ddpg_er_drgb}
env: {plugin: neighborhood}
agent: {plugin: ddpg}
buffer: {plugin: er}
