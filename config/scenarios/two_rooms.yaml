# One component spanning both offices of two_rooms: the robot drove into an office off the corridor
# with poor odometry, so its x is uncertain by +-3.5 m; it faces the door (-y). The offices are the
# same room 7 m apart, so the first scan fits both: DA splits this component in two, ml keeps one.
world: ../worlds/two_rooms.yaml
initial_components:
  - {x: 7.0, y: 5.5, yaw: -1.5708, floor: 0, sigma_x: 3.5, sigma_y: 0.3, sigma_yaw: 0.1, weight: 1.0}
true_starts:  # where the robot truly is; the evaluation runs from each
  - {name: office_b, x: 9.5, y: 5.5, yaw: -1.5708, floor: 0}
  - {name: office_a, x: 2.5, y: 5.5, yaw: -1.5708, floor: 0}
