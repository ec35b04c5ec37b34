# The blind scripted pilot (plugins/agents/pilot) on the neighborhood vision benchmark: it flies
# straight at the destination from the features alone, at cruise_altitude, under the 10 m
# ceiling, and sees nothing. 100 episodes on the held-out worlds.
base: neighborhood.yaml
run: {name: pilot_neighborhood}
agent: {plugin: pilot, params: {cruise_altitude: 8.5}}
