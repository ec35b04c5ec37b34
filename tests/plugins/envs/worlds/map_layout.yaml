# For the top-down map: a tall building at the centre, a house under a roof that hides it,
# a car driving east along the north, and a start and a destination in the open.
size: [200, 200]
start: [-50, -50, -5]
destination: [50, 40, -5]
bodies:
  - {shape: box, kind: ground, position: [0, 0, 0.5], size: [400, 400, 1]}
  - {shape: box, kind: building, position: [0, 0, -15], size: [20, 10, 30]}
  - {shape: box, kind: house, position: [-30, 40, -3], size: [8, 8, 6]}
  - {shape: box, kind: roof, position: [-30, 40, -6.25], size: [9, 9, 0.5]}
  - {shape: box, kind: car, size: [4.5, 1.9, 1.5], path: {speed: 5, waypoints: [[70, -40, -0.79], [70, 40, -0.79]]}}
