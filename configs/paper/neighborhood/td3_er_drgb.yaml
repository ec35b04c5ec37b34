# TD3 + ER on RGB and depth (DRGB) in the static neighbourhood (Section 6.2, Figure 9).
base: ../common.yaml
run: {name: neighborhood_td3_er_drgb}
env: {plugin: neighborhood}
agent: {plugin: td3}
buffer: {plugin: er}
