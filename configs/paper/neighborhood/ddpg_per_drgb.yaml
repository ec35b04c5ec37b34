# DDPG + PER on RGB and depth (DRGB) in the static neighbourhood (Section 6.2, Figure 10).
base: ../common.yaml
run: {name: neighborhood_ddpg_per_drgb}
env: {plugin: neighborhood}
agent: {plugin: ddpg}
buffer: {plugin: per, params: {alpha: 0.6, beta0: 0.4}}
