# No initial belief: set one with initialpose (RViz "2D Pose Estimate") or call global_localization.
initial_components: []
