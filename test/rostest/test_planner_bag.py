#!/usr/bin/python3
"""rostest (planner_bag.test): da_bsp_planner on the four_floors_fwd2 bag, started at the elevator
with one component per floor. Waits are on conditions, with timeouts."""
import math
import sys
import time
import unittest

import rospy
import rostest
from da_bsp_planner.msg import GmmBelief, GroundTruth
from geometry_msgs.msg import PoseWithCovarianceStamped
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

PKG = "da_bsp_planner"


class TestPlannerBag(unittest.TestCase):
    def test_belief_splits_then_resolves_after_fwd2(self):
        rospy.init_node("test_planner_bag")
        beliefs, truths, markers, arrival = [], [], [], [0.0]

        def on_truth(m):
            truths.append(m)
            arrival[0] = time.time()

        rospy.Subscriber("belief", GmmBelief, beliefs.append)
        rospy.Subscriber("ground_truth", GroundTruth, on_truth)
        rospy.Subscriber("belief_markers", MarkerArray, markers.append)
        poses, states = [], []
        rospy.Subscriber("pose", PoseWithCovarianceStamped, poses.append)
        rospy.Subscriber("localization_state", String, lambda m: states.append(m.data))
        # Wall-clock waits: the bag's /clock stops when it ends, and simulated time with it.
        deadline = time.time() + 60.0
        while not (beliefs and truths and poses) and time.time() < deadline:  # pose: its own topic
            time.sleep(0.05)
        self.assertTrue(beliefs, "no belief published")
        first = beliefs[0]
        self.assertGreaterEqual(len({c.floor for c in first.components}), 3, "the belief should span the aliased floors")
        self.assertLess(max(c.weight for c in first.components), 0.5)
        # pose does not claim the floor it cannot know: the floors' spread is in its z variance
        # (3 m apart: about 1.1 m of sigma for four floors at 0.25 each), and the state says so.
        self.assertTrue(poses, "no pose published")
        self.assertGreater(math.sqrt(poses[0].pose.covariance[14]), 1.0)
        # The state follows the belief and pose on its own topic: wait for it too.
        while "ambiguous" not in states and time.time() < deadline:
            time.sleep(0.05)
        self.assertIn("ambiguous", states)
        # Until the bag ends (no ground truth for a second): the robot drove 4 m (fwd_2) and stood.
        while time.time() < deadline and time.time() - arrival[0] < 1.0:
            time.sleep(0.1)
        self.assertGreater(truths[-1].pose.position.x, 5.5, "the bag did not play to its end")
        last, truth = beliefs[-1], truths[-1]
        best = max(last.components, key=lambda c: c.weight)
        self.assertEqual(best.floor, truth.floor, "heaviest on floor %d, truth %d" % (best.floor, truth.floor))
        self.assertGreater(best.weight, 0.9)
        self.assertLess(math.hypot(best.mean.x - truth.pose.position.x, best.mean.y - truth.pose.position.y), 0.3)
        for b in beliefs:
            self.assertAlmostEqual(sum(c.weight for c in b.components), 1.0, places=6)
            self.assertTrue(all(math.isfinite(v) for c in b.components for v in (c.mean.x, c.mean.y, c.mean.theta)))
        self.assertTrue(markers and any(m.type == m.CYLINDER for m in markers[-1].markers))
        self.assertEqual(states[-1], "localized", "localization_state went %s" % states)
        self.assertLess(math.sqrt(poses[-1].pose.covariance[14]), 1.0)


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_planner_bag", TestPlannerBag, sys.argv)
