# A car driving east at 5 m/s in a road's lane, from 20 m west of a drone hovering 1.2 m
# above the lane: the car's front (2.25 m ahead of its centre) meets the drone's side
# (0.235 m from its centre) when the car's centre is 2.485 m west of it, 3.503 s in.
size: [200, 200]
start: [0, 0, -1.2]
destination: [60, 0, -1.2]
start_yaw: 0
bodies:
  - {shape: box, kind: ground, position: [0, 0, 0.5], size: [400, 400, 1]}
  - {shape: box, kind: road, position: [0, 0, -0.02], size: [10, 200, 0.04]}
  - {shape: box, kind: car, size: [4.5, 1.9, 1.5], path: {speed: 5, waypoints: [[0, -20, -0.79], [0, 20, -0.79]]}}
