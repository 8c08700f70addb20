#!/usr/bin/python3
"""rostest of the recorded bags in test/bags (recorded by scripts/record_bags): they replay with the
expected topics, rates, frames and ground truth."""
import math
import os
import sys
import unittest

import rosbag
import rostest

PKG = "da_bsp_planner"
BAGS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "bags")


def load(name):
    path = os.path.join(BAGS, name + ".bag")
    msgs = {}
    with rosbag.Bag(path) as bag:
        for topic, msg, _ in bag.read_messages():
            msgs.setdefault(topic, []).append(msg)
    return path, msgs


def rate(msgs):
    stamps = [m.header.stamp.to_sec() for m in msgs]
    return (len(stamps) - 1) / (stamps[-1] - stamps[0])


class TestBags(unittest.TestCase):
    def check_common(self, name):
        path, msgs = load(name)
        self.assertLess(os.path.getsize(path), 2e6)
        for topic in ("/scan", "/odom", "/tf", "/tf_static", "/ground_truth", "/cmd_vel"):
            self.assertIn(topic, msgs, "%s has no %s" % (name, topic))
        self.assertAlmostEqual(rate(msgs["/scan"]), 10.0, delta=1.0)
        self.assertAlmostEqual(rate(msgs["/odom"]), 50.0, delta=5.0)
        self.assertTrue(all(m.header.frame_id == "laser" and len(m.ranges) == 181 for m in msgs["/scan"]))
        self.assertTrue(all(m.header.frame_id == "odom" and m.child_frame_id == "base_link" for m in msgs["/odom"]))
        tf = [(t.header.frame_id, t.child_frame_id) for m in msgs["/tf"] for t in m.transforms]
        self.assertEqual(set(tf), {("odom", "base_link")})
        static = [(t.header.frame_id, t.child_frame_id) for m in msgs["/tf_static"] for t in m.transforms]
        self.assertIn(("base_link", "laser"), static)
        self.assertTrue(all(m.header.frame_id == "map" for m in msgs["/ground_truth"]))
        return msgs

    def test_four_floors_fwd2(self):
        msgs = self.check_common("four_floors_fwd2")
        truth = msgs["/ground_truth"]
        self.assertTrue(all(m.floor == 1 and m.floor_name == "floor2" for m in truth))
        self.assertAlmostEqual(truth[0].pose.position.x, 2.0, delta=0.01)
        self.assertAlmostEqual(truth[-1].pose.position.x - truth[0].pose.position.x, 4.0, delta=0.3)  # fwd_2

    def test_two_corridors_in_corridor_2(self):
        msgs = self.check_common("two_corridors_c2")
        self.assertTrue(all(7.0 < m.pose.position.y < 10.0 for m in msgs["/ground_truth"]))

    def test_loop_with_a_kidnapping(self):
        msgs = self.check_common("two_rooms_kidnap")
        truth = msgs["/ground_truth"]
        jumps = [math.hypot(b.pose.position.x - a.pose.position.x, b.pose.position.y - a.pose.position.y)
                 for a, b in zip(truth, truth[1:])]
        self.assertEqual(sum(j > 3.0 for j in jumps), 1)  # one teleport; otherwise continuous
        self.assertLess(sorted(jumps)[-2], 0.05)


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_bags", TestBags, sys.argv)
