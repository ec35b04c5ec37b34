# The blind scripted pilot (plugins/agents/pilot) on the city vision benchmark: it flies
# straight at the destination from the features alone, at cruise_altitude, under the 10 m
# ceiling, and sees nothing. 100 episodes on the held-out worlds.
base: city.yaml
run: {name: pilot_city}
agent: {plugin: pilot, params: {cruise_altitude: 8}}
