# TD3 + PER on RGB and depth (DRGB) in the static neighbourhood (Section 6.2, Figure 9).
base: ../common.yaml
run: {name: neighborhood_td3_per_drgb}
env: {plugin: neighborhood}
agent: {plugin: td3}
buffer: {plugin: per, params: {alpha: 0.6, beta0: 0.4}}
