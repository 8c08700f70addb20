#!/usr/bin/python3
"""rostest (closed_loop.test): plan -> execute -> infer disambiguates the floor within 2 steps."""
import sys
import time
import unittest

import rospy
import rostest

PKG = "da_bsp_planner"


class TestClosedLoop(unittest.TestCase):
    def test_finds_the_true_floor(self):
        rospy.init_node("test_closed_loop")
        deadline = time.time() + 120.0
        while time.time() < deadline and not rospy.has_param("/plan_and_execute/outcome"):
            time.sleep(0.2)
        outcome = rospy.get_param("/plan_and_execute/outcome")
        self.assertEqual(outcome["true_floor"], 2)
        self.assertEqual(outcome["floor"], 2)
        self.assertGreater(outcome["weight"], 0.9)
        self.assertLessEqual(outcome["steps"], 2)


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_closed_loop", TestClosedLoop, sys.argv)
