# The paper's start state in four_floors: at the elevator, (2, 0) facing +x, on an unknown floor.
world: ../worlds/four_floors.yaml
initial_components:
  - {x: 2.0, y: 0.0, yaw: 0.0, floor: 0, sigma_xy: 0.1, sigma_yaw: 0.05, weight: 0.25}
  - {x: 2.0, y: 0.0, yaw: 0.0, floor: 1, sigma_xy: 0.1, sigma_yaw: 0.05, weight: 0.25}
  - {x: 2.0, y: 0.0, yaw: 0.0, floor: 2, sigma_xy: 0.1, sigma_yaw: 0.05, weight: 0.25}
  - {x: 2.0, y: 0.0, yaw: 0.0, floor: 3, sigma_xy: 0.1, sigma_yaw: 0.05, weight: 0.25}
true_starts:  # where the robot truly is; the evaluation runs from each
  - {name: floor1, x: 2.0, y: 0.0, yaw: 0.0, floor: 0}
  - {name: floor2, x: 2.0, y: 0.0, yaw: 0.0, floor: 1}
  - {name: floor3, x: 2.0, y: 0.0, yaw: 0.0, floor: 2}
  - {name: floor4, x: 2.0, y: 0.0, yaw: 0.0, floor: 3}
