# The paper's counter-example prior in two_corridors: p1 tight in corridor 1, p2 wide in corridor 2;
# the robot (the bag two_corridors_c2) is in corridor 2 at (10, 8.5).
world: ../worlds/two_corridors.yaml
initial_components:
  - {x: 10.7, y: 2.5, yaw: 0.0, floor: 0, sigma_xy: 0.05, sigma_yaw: 0.01, weight: 0.5}
  - {x: 11.5, y: 8.5, yaw: 0.0, floor: 0, sigma_xy: 1.0, sigma_yaw: 0.05, weight: 0.5}
true_starts:  # where the robot truly is; the evaluation runs from each
  - {name: corridor2, x: 10.0, y: 8.5, yaw: 0.0, floor: 0}
