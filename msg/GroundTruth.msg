# The simulator's true pose of the robot's base and the floor it is on.
Header header          # frame_id: the world frame (map)
geometry_msgs/Pose pose
int32 floor            # index into the world's floors
string floor_name
