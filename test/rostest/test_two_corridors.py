#!/usr/bin/python3
"""rostest (two_corridors_da.test, two_corridors_point.test): on the bag two_corridors_c2, from the
counter-example prior, `da` puts more than 0.8 of the weight on corridor 2 (where the robot is) and
`point` puts it on corridor 1, confidently wrong."""
import sys
import time
import unittest

import rospy
import rostest
from da_bsp_planner.msg import GmmBelief

PKG = "da_bsp_planner"


class TestTwoCorridors(unittest.TestCase):
    def test_weight_on_corridor_2(self):
        rospy.init_node("test_two_corridors")
        policy = rospy.get_param("~policy")
        beliefs, arrival = [], [time.time()]

        def on_belief(m):
            beliefs.append(m)
            arrival[0] = time.time()

        rospy.Subscriber("belief", GmmBelief, on_belief)
        deadline = time.time() + 60.0
        while time.time() < deadline and not (beliefs and time.time() - arrival[0] > 2.0):
            time.sleep(0.1)  # until the bag has ended (wall clock: its /clock stops with it)
        self.assertTrue(beliefs, "no belief")
        updated = [b for b in beliefs if b.header.stamp.to_sec() > 0]
        corridor2 = sum(c.weight for c in updated[-1].components if c.mean.y > 5.5)
        rospy.loginfo("%s: weight on corridor 2: %.3f", policy, corridor2)
        if policy == "da":
            self.assertGreater(corridor2, 0.8)
        else:
            # point commits to corridor 1 (0.000 on corridor 2 in every run here); a node that never
            # updates would keep the prior's share and fail this.
            self.assertLess(corridor2, 0.1)


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_two_corridors", TestTwoCorridors, sys.argv)
