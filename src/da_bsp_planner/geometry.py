"""Planar geometry of ROS messages, for the scripts and rostests."""
import math


def yaw_of(q):
    """The yaw of a geometry_msgs/Quaternion (rotation about z)."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
