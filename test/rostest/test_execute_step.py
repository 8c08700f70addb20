#!/usr/bin/python3
"""rostest (execute_step.test): plan_and_execute with ~on_request serves execute_step. Nothing moves
before a call; one call plans once (plan_result carries it), drives the best primitive's length in the
simulator and names that primitive in its answer."""
import math
import sys
import time
import unittest

import rospy
import rostest
from da_bsp_planner.msg import GroundTruth, PlanResult
from std_srvs.srv import Trigger
from da_bsp_planner.waiting import wait_for

PKG = "da_bsp_planner"


class TestExecuteStep(unittest.TestCase):
    def test_one_call_drives_the_best_primitive(self):
        rospy.init_node("test_execute_step")
        truths, plans = [], []
        rospy.Subscriber("ground_truth", GroundTruth, truths.append)
        rospy.Subscriber("plan_result", PlanResult, plans.append)
        rospy.wait_for_service("execute_step", 60.0)
        self.assertTrue(wait_for(lambda: truths, 30.0), "no ground truth")
        time.sleep(2.0)  # wall time, a few simulated seconds: the executive must not move on its own
        start = truths[-1].pose.position
        self.assertLess(math.hypot(truths[-1].pose.position.x - start.x, truths[-1].pose.position.y - start.y), 0.01)
        self.assertFalse(plans, "a plan before any call")
        res = rospy.ServiceProxy("execute_step", Trigger)()
        self.assertTrue(res.success, res.message)
        self.assertTrue(wait_for(lambda: plans, 10.0), "no plan_result")
        plan = plans[-1]
        self.assertTrue(res.message.startswith(plan.best + " "), "%s does not name the best, %s" % (res.message, plan.best))
        best = next(s for s in plan.scores if s.name == plan.best)
        length = sum(math.hypot(s.x, s.y) for s in best.steps)
        end = truths[-1].pose.position
        moved = math.hypot(end.x - start.x, end.y - start.y)
        rospy.loginfo("execute_step: %s; moved %.2f m of %.2f m", res.message, moved, length)
        self.assertGreater(length, 0.5)
        self.assertAlmostEqual(moved, length, delta=0.3)


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_execute_step", TestExecuteStep, sys.argv)
