# TD3 + PER on RGB only in the static neighbourhood (Section 6.2, Figure 9).
base: ../common.yaml
run: {name: neighborhood_td3_per_rgb}
env: {plugin: neighborhood, params: {depth: false}}
agent: {plugin: td3}
buffer: {plugin: per, params: {alpha: 0.6, beta0: 0.4}}
