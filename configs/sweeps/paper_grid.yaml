# The paper's 16 experiments (Section 6.2, Figures 8-12): two worlds, TD3 and DDPG, ER and
# PER, RGB and RGB + depth, three seeds each. 48 runs of 5000 episodes: spread them with
#   mpirun -n K vnhost sweep configs/sweeps/paper_grid.yaml
# or shorten them for a first look with a `set: {run.episodes: 500}` here.
name: paper_grid
seeds: [1, 2, 3]
grid:
  config:
    - ../paper/neighborhood/td3_er_rgb.yaml
    - ../paper/neighborhood/td3_er_drgb.yaml
    - ../paper/neighborhood/td3_per_rgb.yaml
    - ../paper/neighborhood/td3_per_drgb.yaml
    - ../paper/neighborhood/ddpg_er_rgb.yaml
    - ../paper/neighborhood/ddpg_er_drgb.yaml
    - ../paper/neighborhood/ddpg_per_rgb.yaml
    - ../paper/neighborhood/ddpg_per_drgb.yaml
    - ../paper/city/td3_er_rgb.yaml
    - ../paper/city/td3_er_drgb.yaml
    - ../paper/city/td3_per_rgb.yaml
    - ../paper/city/td3_per_drgb.yaml
    - ../paper/city/ddpg_er_rgb.yaml
    - ../paper/city/ddpg_er_drgb.yaml
    - ../paper/city/ddpg_per_rgb.yaml
    - ../paper/city/ddpg_per_drgb.yaml
report: {last_episodes: 100, smooth: 50, band: min_max}
