# The paper's comparisons (Section 6.2, Figures 8-12) on the learnable recipe
# (docs/results.md): the two worlds × TD3 and DDPG × PER and ER × RGB + depth and RGB, as
# configs/paper/ varies them, three seeds each. 48 runs of the recipe's 1500 episodes, each
# 10-14 minutes on one core while another run has the other (measured on the TD3 + PER + RGB
# + depth runs; the RGB runs are a little cheaper): about 10 core-hours, five hours on a
# 2-core machine. The sweep resumes where it stopped, so it runs in pieces:
#   build/bin/vnhost sweep configs/sweeps/paper_results.yaml --jobs 2
# and over a cluster's cores with mpirun or Slurm (docs/results.md, docs/slurm/).
# The first key varies slowest: the neighbourhood's 8 settings come first, and within them
# TD3's, PER's and RGB + depth's.
name: paper_results
seeds: [1, 2, 3]
grid:
  config: [../learnable/neighborhood.yaml, ../learnable/city.yaml]
  agent.plugin: [td3, ddpg]
  buffer.plugin: [per, er]
  env.params.depth: [true, false]
compare:
  agent: [td3, ddpg]              # claim 1: TD3 beats DDPG in every setting
  buffer: [per, er]               # claim 2: PER beats ER
  env.params.depth: [true, false] # claims 3 and 4: DRGB beats RGB, and converges later
report: {last_episodes: 100, smooth: 50, band: min_max}
