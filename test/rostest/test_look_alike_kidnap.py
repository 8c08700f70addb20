#!/usr/bin/python3
"""rostest (look_alike_kidnap.test): localised on floor1, the robot is teleported to the same spot on
floor3 and drives down the corridor. floor3 lacks floor1's right-hand shelves (x > 12 m): once the
robot is past them, the belief must not hold more than 0.9 on floor1, and it must end on floor3 or
not `localized`. Waits are on conditions, with wall-clock timeouts."""
import math
import sys
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from std_msgs.msg import String
from da_bsp_planner.msg import GmmBelief, GroundTruth
from da_bsp_planner.srv import Teleport
from da_bsp_planner.waiting import wait_for

PKG = "da_bsp_planner"
WRONG, RIGHT = 0, 2  # floor1, floor3


def on_floor(belief, floor):
    return sum(c.weight for c in belief.components if c.floor == floor)


class TestLookAlikeKidnap(unittest.TestCase):
    def test_a_kidnap_to_the_look_alike_floor_ends_right_or_ambiguous(self):
        rospy.init_node("test_look_alike_kidnap")
        beliefs, truths, states = [], [], []
        rospy.Subscriber("belief", GmmBelief, beliefs.append)
        rospy.Subscriber("ground_truth", GroundTruth, truths.append)
        rospy.Subscriber("localization_state", String, lambda m: states.append(m.data))
        cmd = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        rospy.wait_for_service("teleport", 60.0)
        teleport = rospy.ServiceProxy("teleport", Teleport)
        self.assertTrue(wait_for(lambda: beliefs and truths and on_floor(beliefs[-1], WRONG) > 0.9, 60.0),
                        "not localised on floor1 at the start")
        t = truths[-1].pose.position
        r = teleport(x=t.x, y=t.y, yaw=0.0, floor=RIGHT)
        self.assertTrue(r.success, r.message)
        self.assertTrue(wait_for(lambda: truths[-1].floor == RIGHT, 10.0))
        # Down the corridor at 0.5 m/s to x = 16 m: the last 4 m past where the floors differ.
        after = []  # (x, weight on floor1, weight on floor3, state) of each belief once past the shelves
        seen = len(beliefs)
        while truths[-1].pose.position.x < 16.0 and not rospy.is_shutdown():
            twist = Twist()
            twist.linear.x = 0.5
            cmd.publish(twist)
            rospy.sleep(0.05)
            x = truths[-1].pose.position.x
            for b in beliefs[seen:]:
                if x >= 12.5:
                    after.append((x, on_floor(b, WRONG), on_floor(b, RIGHT), states[-1] if states else ""))
            seen = len(beliefs)
        cmd.publish(Twist())
        self.assertTrue(after, "no belief past the shelves")
        worst = max(a[1] for a in after)
        end = after[-1]
        print("[look-alike kidnap] floor1 -> floor3: %d beliefs past x = 12.5 m, at most %.3f on floor1; "
              "at x = %.1f m: floor1 %.3f, floor3 %.3f, %s" % (len(after), worst, end[0], end[1], end[2], end[3]))
        self.assertLessEqual(worst, 0.9, "localised on floor1 past where the floors differ")
        self.assertTrue(end[2] > 0.5 or end[3] != "localized", "ends localised on the wrong floor")


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_look_alike_kidnap", TestLookAlikeKidnap, sys.argv)
