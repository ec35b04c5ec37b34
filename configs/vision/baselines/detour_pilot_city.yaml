# The blind pilot with a detour of its own each episode (a turn drawn in ±0.7 rad from the
# episode's seed, fading between 50 and 25 m from the destination): the vision recipe's
# exploration guide, flown alone. It reads the features only; what it reaches is what a
# blind try at a way round reaches.
base: pilot_city.yaml
run: {name: detour_pilot_city}
agent: {params: {detour_angle: 0.7, detour_distance: 25}}
