# The learnable recipe (common.yaml) in the static neighbourhood: TD3 + PER on RGB and depth,
# which configs/sweeps/paper_results.yaml varies as configs/paper/ does. PER's alpha 0.6 and
# beta0 0.4 are the plugin's defaults, the paper's values, so that `buffer.plugin=er` is
# all an ER run changes.
base: common.yaml
run: {name: learnable_neighborhood}
env: {plugin: neighborhood}
agent: {plugin: td3}
buffer: {plugin: per}
