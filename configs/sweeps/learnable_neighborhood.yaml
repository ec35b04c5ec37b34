# The drone learns (docs/results.md): TD3 + PER on RGB and depth in the neighbourhood, on
# the learnable recipe, three seeds. About 10-14 minutes a run, two at once on a 2-core machine.
name: learnable_neighborhood
config: ../learnable/neighborhood_td3_per_drgb.yaml
seeds: [1, 2, 3]
report: {last_episodes: 100, smooth: 50, band: min_max}
