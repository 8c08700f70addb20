#!/usr/bin/python3
"""rostest (kidnap_bag.test): da_bsp_planner on two_rooms_kidnap.bag. After the teleport into office_b
the node must say it is lost (the diagnostics' recoveries counter rises) and end on office_b or holding
both offices (identical rooms), never with all its weight in office_a. Waits are on conditions."""
import math
import sys
import time
import unittest

import rospy
from da_bsp_planner.waiting import wait_for_newer
import rostest
from da_bsp_planner.msg import GmmBelief, GroundTruth
from diagnostic_msgs.msg import DiagnosticArray
from std_msgs.msg import String

PKG = "da_bsp_planner"


def in_office_a(c):
    return 1.0 <= c.mean.x <= 6.0 and 3.0 <= c.mean.y <= 8.0


class TestKidnapBag(unittest.TestCase):
    def test_kidnap_is_noticed_and_recovered(self):
        rospy.init_node("test_kidnap_bag")
        beliefs, truths, diagnostics, states, arrival = [], [], [], [], [0.0]

        def on_truth(m):
            truths.append(m)
            arrival[0] = time.time()

        rospy.Subscriber("belief", GmmBelief, beliefs.append)
        rospy.Subscriber("ground_truth", GroundTruth, on_truth)
        rospy.Subscriber("/diagnostics", DiagnosticArray, diagnostics.append)
        rospy.Subscriber("localization_state", String, lambda m: states.append(m.data))
        deadline = time.time() + 100.0
        while not truths and time.time() < deadline:
            time.sleep(0.05)
        # Until the bag ends: no ground truth for 1.5 s of wall time.
        while time.time() < deadline and time.time() - arrival[0] < 1.5:
            time.sleep(0.1)
        self.assertTrue(truths and beliefs, "the bag did not play")
        truth = truths[-1].pose.position
        self.assertGreater(truth.x, 8.0, "the bag should end in office_b")
        last = beliefs[-1]
        on_a = sum(c.weight for c in last.components if in_office_a(c))
        near = sum(c.weight for c in last.components if math.hypot(c.mean.x - truth.x, c.mean.y - truth.y) < 1.0)
        print("[kidnap bag] end: %.3f within 1 m of the truth, %.3f in office_a; states %s" % (near, on_a, states))
        self.assertLess(on_a, 0.99, "all the weight in office_a, the robot in office_b")
        self.assertGreater(near, 0.3, "the truth's office holds too little")
        # A diagnostics message published after the bag ended (they come at 1 Hz).
        self.assertTrue(wait_for_newer(diagnostics), "no diagnostics after the bag")
        values = {v.key: v.value for v in diagnostics[-1].status[0].values}
        self.assertGreaterEqual(int(values["recoveries"]), 1, "the kidnapping was not noticed")
        self.assertIn("lost", states)


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_kidnap_bag", TestKidnapBag, sys.argv)
