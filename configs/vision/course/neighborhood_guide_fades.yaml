# The 0.5 s recipe (neighborhood_fine.yaml beside this file) with a guide that fades: ε, the
# share of training episodes the blind detour guide flies, falls from 1 to 0.1 over 2000
# episodes, in place of 1 to 0.5 over 1000. The guide alone arrives in 19% of these worlds;
# from about episode 1500 the learner arrives in more, and with ε held at 0.5 half of every
# later episode was still the guide's. Here nine in ten late episodes are the learner's own,
# flown with TD3's exploration noise (docs/results.md, "A guide that fades").
# Its evaluations during training fly the validation neighbourhoods 20,001-20,100, where this
# setting was chosen; the held-out ones are flown after training:
#   vnhost eval RUN --checkpoint RUN --set 'run.eval_worlds=[100001,100100]' --out RUN/heldout
# The recipe's guide: --set exploration.epsilon.end=0.5 --set exploration.epsilon.decay_episodes=1000
base: neighborhood_fine.yaml
run: {name: vision_course_guide_fades_neighborhood, eval_worlds: [20001, 20100]}
exploration:
  epsilon: {start: 1.0, end: 0.1, decay_episodes: 2000}
