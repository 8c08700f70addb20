#!/usr/bin/python3
"""rostest (amcl_drop_in.test): the node where AMCL ran. An initialpose as RViz sends it, at the bag's
start, gives amcl_pose in the map frame within 0.3 m of the truth; before it, as AMCL, the node starts
from initial_pose_x/y/a (0, 0, 0), publishes map->odom from the first scan and latches amcl_pose; global_localization and
request_nomotion_update answer; set_map starts it again on a map and a pose; the node's own grid is on da_bsp_planner/map, not on map. With
~map_topic (amcl_map_topic.test) the map comes from map_server's stand-in and the node publishes none."""
import math
import sys
import time
import unittest

import rosgraph
import rospy
import rostest
import rosservice
from da_bsp_planner.msg import GroundTruth
from geometry_msgs.msg import PoseArray, PoseWithCovarianceStamped
from nav_msgs.msg import OccupancyGrid
from nav_msgs.srv import SetMap
from tf2_msgs.msg import TFMessage
from diagnostic_msgs.msg import DiagnosticArray
from std_srvs.srv import Empty

PKG = "da_bsp_planner"


class TestAmclDropIn(unittest.TestCase):
    def test_amcl_names_and_pose(self):
        rospy.init_node("test_amcl_drop_in")
        poses, truths, map_odom, clouds = [], [], [], []
        rospy.Subscriber("particlecloud", PoseArray, clouds.append)
        rospy.Subscriber("amcl_pose", PoseWithCovarianceStamped, poses.append)
        rospy.Subscriber("/tf", TFMessage, lambda m: map_odom.extend(t for t in m.transforms if t.child_frame_id == "odom"))
        rospy.Subscriber("ground_truth", GroundTruth, truths.append)
        for name in ("global_localization", "request_nomotion_update"):
            rospy.wait_for_service(name, timeout=30.0)
        # The node is `amcl`, and AMCL's names in its namespace were read (or warned about).
        if not rospy.get_param("~map_topic", False):
            self.assertEqual(rospy.get_param("/amcl/max_beams", None), 30, "laser_max_beams not read as max_beams")
            self.assertAlmostEqual(rospy.get_param("/amcl/odom_alpha_rot_rot", 0.0), 0.2, 9, "odom_alpha1 not read")
            diagnostics = rospy.wait_for_message("/diagnostics", DiagnosticArray, timeout=10.0)
            values = {v.key: v.value for v in diagnostics.status[0].values}
            self.assertIn("min_particles", values.get("AMCL parameters ignored", ""), "min_particles ignored in silence")
        # The first ground truth: the bag plays; the robot's start, where an AMCL user would click.
        deadline = time.time() + 40.0
        while not truths and time.time() < deadline:
            time.sleep(0.05)
        self.assertTrue(truths, "the bag did not play")
        # No initialpose yet: AMCL's start pose is the belief, so amcl_pose and map->odom come with the scans.
        while time.time() < deadline and not (poses and map_odom):
            time.sleep(0.05)
        self.assertTrue(poses, "no amcl_pose before an initialpose (AMCL starts from initial_pose_x/y/a)")
        self.assertTrue(map_odom, "no map->odom before an initialpose (move_base would wait forever)")
        self.assertEqual(poses[0]._connection_header.get("latching"), "1", "amcl_pose is not latched")
        for name in ("global_localization", "request_nomotion_update"):
            rospy.ServiceProxy(name, Empty)()  # answers
        start = truths[0]
        initial = PoseWithCovarianceStamped()
        initial.header.frame_id = "map"
        initial.header.stamp = rospy.Time.now()
        initial.pose.pose.position.x = start.pose.position.x
        initial.pose.pose.position.y = start.pose.position.y
        initial.pose.pose.orientation = start.pose.orientation
        initial.pose.covariance[0] = initial.pose.covariance[7] = 0.04
        initial.pose.covariance[35] = 0.01
        pub = rospy.Publisher("initialpose", PoseWithCovarianceStamped, queue_size=1, latch=True)
        pub.publish(initial)
        sent = rospy.Time.now()
        # An amcl_pose stamped after the initial pose, and the truth at that time.
        while time.time() < deadline and not any(p.header.stamp > sent for p in poses):
            time.sleep(0.05)
        after = [p for p in poses if p.header.stamp > sent]
        self.assertTrue(after, "no amcl_pose after the initial pose")
        p = after[0]
        self.assertEqual(p.header.frame_id, "map")
        truth = min(truths, key=lambda t: abs((t.header.stamp - p.header.stamp).to_sec()))
        err = math.hypot(p.pose.pose.position.x - truth.pose.position.x, p.pose.pose.position.y - truth.pose.position.y)
        print("[amcl drop-in] amcl_pose %.2f m from the truth" % err)
        self.assertLess(err, 0.3)
        # particlecloud: poses drawn from the mixture, most of them near amcl_pose once localized.
        # drawn from the belief of that pose; on its own topic, so it may come a moment after amcl_pose
        while time.time() < deadline and not any(c.header.stamp == p.header.stamp for c in clouds):
            time.sleep(0.05)
        same = [c for c in clouds if c.header.stamp == p.header.stamp]
        self.assertTrue(same and same[0].poses, "no particlecloud with amcl_pose's stamp")
        cloud = same[0]
        near = sum(math.hypot(q.position.x - p.pose.pose.position.x, q.position.y - p.pose.pose.position.y) < 1.0 for q in cloud.poses)
        print("[amcl drop-in] particlecloud: %d poses, %d within 1 m of amcl_pose" % (len(cloud.poses), near))
        self.assertEqual(cloud.header.frame_id, "map")
        self.assertGreater(near, len(cloud.poses) // 2)
        # save_pose_rate (0.5 Hz, AMCL's): ~initial_pose_* follow the pose, so a restart resumes there.
        name = "/amcl/initial_pose_x"
        deadline = time.time() + 5.0
        while time.time() < deadline and abs(rospy.get_param(name, 0.0) - poses[-1].pose.pose.position.x) > 0.3:
            time.sleep(0.1)
        self.assertLess(abs(rospy.get_param(name, 0.0) - poses[-1].pose.pose.position.x), 0.3, "%s not kept up to date" % name)
        topics = dict(rospy.get_published_topics())
        if rospy.get_param("~map_topic", False):
            # The map came from map_server (its stand-in); the node publishes none of its own.
            publishers = dict(rosgraph.Master("/test_amcl_drop_in").getSystemState()[0])
            self.assertEqual(publishers.get("/map"), ["/publish_map"])
            self.assertNotIn("/da_bsp_planner/map", topics)
        else:
            self.assertIn("/da_bsp_planner/map", topics)
            self.assertNotIn("/map", topics, "the node publishes map, which is map_server's")
        self.assertIn("/request_nomotion_update", rosservice.get_service_list())
        # set_map (AMCL's): a map and a pose on it. A pose off the map is refused; one at the robot is
        # taken, and amcl_pose comes from it on the new map.
        grid = rospy.wait_for_message("/map" if rospy.get_param("~map_topic", False) else "/da_bsp_planner/map",
                                      OccupancyGrid, timeout=10.0)
        set_map = rospy.ServiceProxy("set_map", SetMap)
        off = PoseWithCovarianceStamped()
        off.header.frame_id = "map"
        off.pose.pose.position.x = 1e6
        off.pose.pose.orientation.w = 1.0
        self.assertFalse(set_map(grid, off).success, "set_map took a pose 1000 km off the map")
        here = PoseWithCovarianceStamped()
        here.header.frame_id = "map"
        here.pose = poses[-1].pose
        sent = rospy.Time.now()
        self.assertTrue(set_map(grid, here).success)
        deadline = time.time() + 20.0
        while time.time() < deadline and not any(q.header.stamp > sent for q in poses):
            time.sleep(0.05)
        after = [q for q in poses if q.header.stamp > sent]
        self.assertTrue(after, "no amcl_pose after set_map")
        moved = math.hypot(after[0].pose.pose.position.x - here.pose.pose.position.x,
                           after[0].pose.pose.position.y - here.pose.pose.position.y)
        print("[amcl drop-in] set_map: the first amcl_pose on the new map %.2f m from the pose sent" % moved)
        self.assertLess(moved, 0.5)


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_amcl_drop_in", TestAmclDropIn, sys.argv)
