# Which reward term matters (Eq. 12): TD3 + PER on RGB and depth in the neighbourhood with
# the full reward, and with each of the four terms left out in turn; three seeds each.
name: reward_ablation
config: ../paper/neighborhood/td3_per_drgb.yaml
seeds: [1, 2, 3]
ablate: rewards
report: {last_episodes: 100, smooth: 50, band: min_max}
