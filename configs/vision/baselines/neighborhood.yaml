# The neighborhood vision benchmark (../neighborhood.yaml) for an agent that learns nothing: one training
# episode, then the 100 evaluation episodes on the held-out worlds. The learner's params,
# its buffer's and the exploration guide are taken out, so that each scripted agent here
# sets its own.
base: ../neighborhood.yaml
run: {episodes: 1, checkpoint_every: 0, trajectories: 0}
agent: {params: null}
buffer: {plugin: er, params: null}
exploration: {guide: null}
