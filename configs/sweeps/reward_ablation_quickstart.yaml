# Which of the paper's reward terms (Eqs. 8-11) the learning needs, on a recipe that learns:
# the quickstart's (TD3 + PER on the features in the neighbourhood, about a minute a run),
# with the full reward and with each term left out in turn; three seeds each. (The same on the
# paper's config, reward_ablation.yaml, learns nothing with any reward, so it cannot say.)
# The learnable recipe's fifth term, progress, is left out too; time_step is in the reward
# with weight 0 there, so it gets no variant (leaving it out gave the full reward's runs,
# bit for bit).
name: reward_ablation_quickstart
config: ../quickstart.yaml
seeds: [1, 2, 3]
ablate: rewards
report: {last_episodes: 100, smooth: 50, band: min_max}
