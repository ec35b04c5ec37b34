# The scripted pilot in the paper's city, with the paper's limits as neighborhood.yaml,
# which this builds on. The straight line runs through high-rises (15-60 m, far above the
# ceiling), so the pilot flies the street: to the crossing at (50, 3), then east along the
# road, at 8 m (over the cars and pedestrians, under the 12 m ceiling).
base: neighborhood.yaml
run: {name: pilot_city}
env: {plugin: city}
agent: {params: {waypoints: [50, 3], cruise_altitude: 8}}
