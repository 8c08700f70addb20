#!/usr/bin/python3
"""rostest (closed_loop.test, two_rooms.test): the live closed loop (simulator,
planner, executive) ends as ~expect says, within ~max_steps primitives:
  found            localised on the true floor within 0.5 m of the truth;
  confident_wrong  localised on a wrong mode: the catastrophic case of a hard data association."""
import sys
import time
import unittest

import rospy
import rostest
from da_bsp_planner.grading import describe, grade
from da_bsp_planner.msg import GroundTruth

PKG = "da_bsp_planner"


class TestClosedLoop(unittest.TestCase):
    def test_outcome(self):
        rospy.init_node("test_closed_loop")
        truths = []
        rospy.Subscriber("ground_truth", GroundTruth, truths.append)
        expect = rospy.get_param("~expect", "found")
        if expect not in ("found", "confident_wrong"):  # the launch file's argument, not the node's behaviour
            raise ValueError("~expect must be found or confident_wrong, got %r" % expect)
        max_steps = rospy.get_param("~max_steps", 2)
        deadline = time.time() + rospy.get_param("~timeout", 120.0)
        while time.time() < deadline and not rospy.has_param("/plan_and_execute/outcome"):
            time.sleep(0.2)
        self.assertTrue(rospy.has_param("/plan_and_execute/outcome"), "the executive did not finish")
        outcome = rospy.get_param("/plan_and_execute/outcome")
        # The simulator's ground truth at 50 Hz: an executive that stops at once can finish before
        # the first one reached this subscriber.
        deadline = time.time() + 10.0
        while not truths and time.time() < deadline:
            time.sleep(0.05)
        self.assertTrue(truths, "no ground truth")
        t = truths[-1]
        outcome.update(grade(outcome, t.floor, t.pose.position.x, t.pose.position.y))
        rospy.loginfo("outcome: %s (%s)", outcome, describe(outcome))
        self.assertTrue(outcome[expect], "expected %s, got %s" % (expect, outcome))
        self.assertGreater(outcome["weight"], 0.9)
        self.assertLessEqual(outcome["steps"], max_steps)
        if rospy.has_param("~true_floor"):
            self.assertEqual(outcome["true_floor"], rospy.get_param("~true_floor"))


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_closed_loop", TestClosedLoop, sys.argv)
