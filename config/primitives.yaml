# Candidate motion primitives of the planner: body-frame increments [dx m, dy m, dyaw rad], executed in
# order. fwd_1, fwd_2 and bwd_1 are the paper's (one step of 2 m forward, two, one back).
primitives:
  - {name: fwd_1, steps: [[2.0, 0.0, 0.0]]}
  - {name: fwd_2, steps: [[2.0, 0.0, 0.0], [2.0, 0.0, 0.0]]}
  - {name: bwd_1, steps: [[-2.0, 0.0, 0.0]]}
  - {name: turn_left, steps: [[0.0, 0.0, 1.5707963267948966]]}
  - {name: turn_right, steps: [[0.0, 0.0, -1.5707963267948966]]}
