# The Willow Garage office building (one floor, many near-identical offices), from ../shared/data.
# Scenes: automatic 4 m places. The map is not copied into the repository.
frame: map
laser_height: 0.3
scene_size: 4.0
max_distance: 2.0
floors:
  - {name: willow, elevation: 0.0, map: "${DA_BSP_SHARED_DATA}/maps/willow-full.yaml"}
