# An open field with the destination 30 m north of the start: a short flight reaches it.
size: [200, 200]
start: [0, 0, -5]
destination: [30, 0, -5]
bodies:
  - {shape: box, kind: ground, position: [0, 0, 0.5], size: [400, 400, 1]}
