#!/usr/bin/python3
"""rostest (olin_global.test): global localizations on the real Olin bag at 2x. While the node
searches (seconds on this map), tf map->odom keeps coming (no gap above 0.35 s of wall time from the
first one to the end of the bag), every scan of the bag is handled, and /diagnostics reports the
search's duration. Waits are on conditions, with wall-clock timeouts."""
import sys
import time
import unittest

import rospy
import rostest
from da_bsp_planner.waiting import wait_for_newer
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import LaserScan
from std_srvs.srv import Empty
from tf2_msgs.msg import TFMessage

PKG = "da_bsp_planner"
MAX_GAP = 0.35  # [s] of wall time between two map->odom (the bag at 2x: a scan every 0.065 s; 0.43-0.58 s before)


class TestOlinGlobal(unittest.TestCase):
    def test_tf_keeps_coming_while_the_node_searches(self):
        rospy.init_node("test_olin_global")
        map_odom, scans, diagnostics = [], [0, time.time()], []

        def on_tf(m):
            if any(t.header.frame_id == "map" and t.child_frame_id == "odom" for t in m.transforms):
                map_odom.append(time.time())

        def on_scan(_):
            scans[0] += 1
            scans[1] = time.time()

        rospy.Subscriber("/tf", TFMessage, on_tf)
        rospy.Subscriber("scan", LaserScan, on_scan)
        rospy.Subscriber("/diagnostics", DiagnosticArray, diagnostics.append)
        rospy.wait_for_service("global_localization", 60.0)
        search = rospy.ServiceProxy("global_localization", Empty)
        search()
        deadline = time.time() + 100.0
        while time.time() < deadline and not scans[0]:
            time.sleep(0.05)
        self.assertTrue(scans[0], "the bag did not play")
        for at in (100, 200):  # two more searches while the robot drives
            while time.time() < deadline and scans[0] < at:
                time.sleep(0.02)
            search()
        while time.time() < deadline and time.time() - scans[1] < 3.0:  # until the bag ends
            time.sleep(0.1)
        self.assertGreater(scans[0], 300, "the bag did not play to its end")
        self.assertTrue(map_odom, "no map->odom")
        end = scans[1]
        stamps = [t for t in map_odom if t <= end]
        gaps = [b - a for a, b in zip(stamps, stamps[1:])]
        self.assertTrue(wait_for_newer(diagnostics), "no diagnostics after the bag")
        values = {v.key: v.value for v in diagnostics[-1].status[0].values}
        print("[olin global] %d scans, %d handled; %d map->odom, largest gap %.2f s of wall time; diagnostics: "
              "global searches %s, last %s s" % (scans[0], int(values["scans"]), len(stamps), max(gaps or [0.0]),
                                                  values.get("global searches"), values.get("last global search [s]")))
        self.assertLessEqual(max(gaps or [0.0]), MAX_GAP, "map->odom stopped while the node searched")
        self.assertEqual(int(values["scans"]), scans[0], "scans lost")
        self.assertGreaterEqual(int(values.get("global searches", "0")), 3)
        self.assertGreater(float(values.get("last global search [s]", "0")), 0.0)


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_olin_global", TestOlinGlobal, sys.argv)
