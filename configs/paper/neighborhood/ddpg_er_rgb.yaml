# DDPG + ER on RGB only in the static neighbourhood (Section 6.2, Figure 10).
base: ../common.yaml
run: {name: neighborhood_ddpg_er_rgb}
env: {plugin: neighborhood, params: {depth: false}}
agent: {plugin: ddpg}
buffer: {plugin: er}
