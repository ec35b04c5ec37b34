# A drone 1 m up looking north along a road. A car drives east across its view, its near
# side 10 m ahead, at 5 m/s from 20 m west: in front of the camera at t = 4 s. A pedestrian
# walks east across it at 1.4 m/s, near side 6 m ahead, from 7 m west: in front at t = 5 s.
size: [200, 200]
start: [0, 0, -1]
destination: [60, 0, -1]
start_yaw: 0
bodies:
  - {shape: box, kind: ground, position: [0, 0, 0.5], size: [400, 400, 1]}
  - {shape: box, kind: car, size: [4.5, 1.9, 1.5], path: {speed: 5, waypoints: [[10.95, -20, -0.79], [10.95, 20, -0.79]]}}
  - {shape: cylinder, kind: pedestrian, size: [0.5, 0.5, 1.75], path: {speed: 1.4, waypoints: [[6.25, -7, -0.875], [6.25, 7, -0.875]]}}
