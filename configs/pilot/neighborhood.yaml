# The scripted pilot (plugins/agents/pilot) in the paper's neighbourhood, with the paper's
# limits (10 steps of 1 s, 100 m, ±45°) and the 12 m ceiling of ../paper/common.yaml. It
# flies straight at 10.5 m, over every roof (≤ 9.5 m); under the printed 10 m ceiling
# (--set env.params.max_altitude=10) no height is left for that. It learns nothing: one
# training episode, then 100 deterministic ones. It reads the velocity and the command the
# drone holds, which the Eq. (5) features lack; the action stays the paper's delta (Eq. 7).
base: ../paper/neighborhood/td3_per_drgb.yaml
run: {name: pilot_neighborhood, episodes: 1, eval_episodes: 100, checkpoint_every: 0, trajectories: 0}
env: {params: {images: false, observe_velocity: true, observe_command: true}}
agent: {plugin: pilot, params: null}   # null: none of the base's TD3 params
buffer: {plugin: er, params: null}   # replaced whole: no PER params
