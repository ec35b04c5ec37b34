# Which of the reward's terms the vision benchmark's learning needs: the neighbourhood's
# recipe (../vision/course/neighborhood_guide_fades.yaml: TD3 on RGB + depth, 5000
# episodes, about 33 minutes a run on one core) with the full reward and with each term
# left out in turn, three seeds each. The recipe weighs the orientation (Eq. 10) and
# time-step (Eq. 11) terms 0 (../vision/course/neighborhood.yaml says why), so they get no
# variant: the runs leave out the collision (Eq. 8), distance (Eq. 9) and progress terms.
# Its final evaluations fly the validation neighbourhoods; docs/results.md flies each final
# policy on the held-out ones too, and gives the variant without distance, whose three seeds
# split, seeds 4 and 5 as well. Checkpoints every 100 episodes: a stopped sweep goes on
# where each run stopped.
name: reward_ablation_vision
config: ../vision/course/neighborhood_guide_fades.yaml
seeds: [1, 2, 3]
set: {run.checkpoint_every: 100}
ablate: rewards
report: {last_episodes: 100, smooth: 50, band: min_max}
