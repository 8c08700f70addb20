# A robot that wakes up lost in the Willow Garage office building (the real map from ../shared/data):
# no start belief; global_localization from its first scan (the executive or the RViz panel calls it).
world: ../worlds/willow.yaml
initial_components: []
true_starts:  # where the robot truly is (active_loc's first random start in willow)
  - {name: office, x: 26.35, y: 7.18, yaw: -3.01, floor: 0}
