# One component of the belief mixture: a Gaussian over the base pose (x, y, yaw) in the world frame.
float64 weight
geometry_msgs/Pose2D mean
float64[9] covariance   # row-major 3x3 over (x [m], y [m], yaw [rad])
int32 floor             # index into the world's floors
string floor_name
int32 scene             # the scene A_i of the last update that produced it (-1: none)
string scene_name
