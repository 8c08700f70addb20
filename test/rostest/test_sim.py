#!/usr/bin/python3
"""rostest of aliased_world_sim (test/rostest/sim.test): it runs four_floors from the elevator of
floor 2, publishing /clock at 4x real time. Every wait is on a condition with a timeout."""
import math
import os
import subprocess
import sys
import time
import unittest

import rospy
import rostest
import yaml
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from da_bsp_planner.msg import GroundTruth
from da_bsp_planner.srv import Teleport
from da_bsp_planner.geometry import yaw_of

PKG = "da_bsp_planner"


class Recorder:
    """Keeps the messages of a topic, with the sim time they arrived."""

    def __init__(self, topic, kind):
        self.msgs = []
        self.sub = rospy.Subscriber(topic, kind, lambda m: self.msgs.append(m), queue_size=100)

    def wait(self, count, timeout=30.0):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while len(self.msgs) < count and rospy.Time.now() < deadline and not rospy.is_shutdown():
            rospy.sleep(0.01)
        return len(self.msgs) >= count


def wait_for(condition, timeout=30.0):
    deadline = rospy.Time.now() + rospy.Duration(timeout)
    while not condition():
        if rospy.Time.now() > deadline or rospy.is_shutdown():
            return False
        rospy.sleep(0.01)
    return True


class TestSim(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim")
        wait_for(lambda: rospy.Time.now() > rospy.Time(0), 30.0)  # /clock is running
        cls.cmd = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        rospy.wait_for_service("teleport", 30.0)
        cls.teleport = rospy.ServiceProxy("teleport", Teleport)

    def drive(self, v, w, seconds):
        end = rospy.Time.now() + rospy.Duration(seconds)
        while rospy.Time.now() < end and not rospy.is_shutdown():
            t = Twist()
            t.linear.x, t.angular.z = v, w
            self.cmd.publish(t)
            rospy.sleep(0.05)

    def test_1_topics_frames_and_rates(self):
        scans, odom, truth = Recorder("scan", LaserScan), Recorder("odom", Odometry), Recorder("ground_truth", GroundTruth)
        start = rospy.Time.now()
        self.assertTrue(scans.wait(21))
        span = (scans.msgs[-1].header.stamp - scans.msgs[0].header.stamp).to_sec()
        self.assertAlmostEqual((len(scans.msgs) - 1) / span, 10.0, delta=1.0)
        self.assertTrue(odom.wait(50))
        span = (odom.msgs[-1].header.stamp - odom.msgs[0].header.stamp).to_sec()
        self.assertAlmostEqual((len(odom.msgs) - 1) / span, 50.0, delta=5.0)
        s = scans.msgs[-1]
        self.assertEqual(s.header.frame_id, "laser")
        self.assertEqual(len(s.ranges), 181)
        self.assertAlmostEqual(s.angle_max - s.angle_min, math.pi, places=5)
        self.assertEqual(odom.msgs[-1].header.frame_id, "odom")
        self.assertEqual(odom.msgs[-1].child_frame_id, "base_link")
        self.assertTrue(truth.wait(5))
        self.assertEqual(truth.msgs[-1].header.frame_id, "map")
        self.assertEqual(truth.msgs[-1].floor, 1)
        self.assertEqual(truth.msgs[-1].floor_name, "floor2")
        self.assertAlmostEqual(truth.msgs[-1].pose.position.z, 3.0)
        self.assertGreater(s.header.stamp, start)

    def test_2_teleport(self):
        truth = Recorder("ground_truth", GroundTruth)
        r = self.teleport(x=10.0, y=-0.5, yaw=1.0, floor=3)
        self.assertTrue(r.success, r.message)
        self.assertTrue(wait_for(lambda: truth.msgs and truth.msgs[-1].floor == 3 and
                                 abs(truth.msgs[-1].pose.position.x - 10.0) < 1e-6))
        self.assertAlmostEqual(yaw_of(truth.msgs[-1].pose.orientation), 1.0, places=5)
        bad = self.teleport(x=10.0, y=1.5, yaw=0.0, floor=3)  # inside the corridor wall
        self.assertFalse(bad.success)
        self.assertIn("not free", bad.message)
        bad = self.teleport(x=10.0, y=0.0, yaw=0.0, floor=9)
        self.assertFalse(bad.success)
        self.assertIn("unknown floor", bad.message)
        self.assertTrue(self.teleport(x=2.0, y=0.0, yaw=0.0, floor=1).success)

    def test_3_odometry_follows_the_truth(self):
        self.assertTrue(self.teleport(x=2.0, y=0.0, yaw=0.0, floor=1).success)
        truth, odom = Recorder("ground_truth", GroundTruth), Recorder("odom", Odometry)
        self.assertTrue(truth.wait(2) and odom.wait(2))
        t0, o0 = truth.msgs[-1].pose, odom.msgs[-1].pose.pose
        self.drive(0.5, 0.0, 6.0)
        # Until the robot has stopped: two ground truths 0.2 s of sim time apart at the same place.
        deadline = time.time() + 10.0

        def stopped():
            m = truth.msgs
            old = [x for x in m if x.header.stamp <= m[-1].header.stamp - rospy.Duration(0.2)]
            return old and math.hypot(m[-1].pose.position.x - old[-1].pose.position.x,
                                      m[-1].pose.position.y - old[-1].pose.position.y) < 1e-3
        while not stopped() and time.time() < deadline:
            time.sleep(0.05)
        self.assertTrue(stopped(), "the robot did not stop")
        t1, o1 = truth.msgs[-1].pose, odom.msgs[-1].pose.pose
        dt = math.hypot(t1.position.x - t0.position.x, t1.position.y - t0.position.y)
        do = math.hypot(o1.position.x - o0.position.x, o1.position.y - o0.position.y)
        self.assertGreater(dt, 2.0)
        self.assertAlmostEqual(do, dt, delta=0.05 * dt)  # drift and noise: a few percent

    def test_4_bad_cmd_vel_is_dropped_or_clamped(self):
        self.assertTrue(self.teleport(x=2.0, y=0.0, yaw=0.0, floor=1).success)
        odom = Recorder("odom", Odometry)
        t = Twist()
        t.linear.x = float("nan")
        for _ in range(20):
            self.cmd.publish(t)
            rospy.sleep(0.05)
        self.assertTrue(odom.wait(5))
        self.assertEqual(odom.msgs[-1].twist.twist.linear.x, 0.0)  # NaN dropped
        self.drive(1e6, 0.0, 3.0)
        self.assertLessEqual(max(m.twist.twist.linear.x for m in odom.msgs), 0.75 + 1e-9)  # clamped
        self.assertAlmostEqual(odom.msgs[-1].twist.twist.linear.x, 0.75, places=6)

    def test_5_never_through_a_wall(self):
        self.assertTrue(self.teleport(x=8.0, y=0.0, yaw=math.pi / 2, floor=1).success)  # facing the left wall
        truth = Recorder("ground_truth", GroundTruth)
        self.drive(0.75, 0.0, 5.0)
        self.assertTrue(truth.wait(10))
        self.assertLess(max(m.pose.position.y for m in truth.msgs), 1.5 - 0.25 + 0.05)

    def test_6_shipped_config_starts_and_bad_parameters_stop_startup(self):
        # The node started with the shipped config (its values are checked against the code's defaults
        # by test_config_defaults.cpp); a bad value stops start-up with a message naming it.
        path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "config", "aliased_world_sim.yaml")
        with open(path) as f:
            config = yaml.safe_load(f)
        self.assertEqual(rospy.get_param("/aliased_world_sim/max_linear_speed"), config["max_linear_speed"])
        world = rospy.get_param("/aliased_world_sim/world")
        for name, value in (("max_linear_speed", -1.0), ("sim_step", 0.0), ("range_noise", float("nan"))):
            proc = subprocess.run(["rosrun", PKG, "aliased_world_sim", "__name:=bad_sim_%s" % name,
                                   "_world:=%s" % world, "_%s:=%s" % (name, value)],
                                  capture_output=True, text=True, timeout=60)
            self.assertNotEqual(proc.returncode, 0, name)
            self.assertIn(name, proc.stdout + proc.stderr, name)


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_sim", TestSim, sys.argv)
