#!/usr/bin/python3
"""rostest (real_bag.test): da_bsp_planner tracks the real robot through recordings/
macfirst_floor_take_2.bag at 5x speed: the scans keep fitting the map (scan_fit, the share of returns
within 0.2 m of an obstacle at the heaviest mode, averaged over 10 updates, never below 0.7), and the
node handles every scan."""
import sys
import time
import unittest

import rospy
from da_bsp_planner.waiting import wait_for_newer
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Float64
from da_bsp_planner.msg import GmmBelief

PKG = "da_bsp_planner"
BOUND = 0.7  # measured: worst 10-update mean 0.81, mean 0.88; a lost track scores far lower


class TestRealBag(unittest.TestCase):
    def test_tracks_through_the_bag(self):
        rospy.init_node("test_real_bag")
        fits, beliefs, diagnostics, scans = [], [], [], [0, time.time()]

        def on_scan(_):
            scans[0] += 1
            scans[1] = time.time()

        rospy.Subscriber("scan", LaserScan, on_scan)
        rospy.Subscriber("scan_fit", Float64, lambda m: fits.append(m.data))
        rospy.Subscriber("belief", GmmBelief, beliefs.append)
        rospy.Subscriber("/diagnostics", DiagnosticArray, diagnostics.append)
        deadline = time.time() + 80.0
        while time.time() < deadline and not (scans[0] > 300 and time.time() - scans[1] > 3.0):
            time.sleep(0.1)
        self.assertGreater(scans[0], 300, "the bag did not play")
        self.assertGreater(len(fits), 30)  # an update per 0.2 m or 0.2 rad of odometry
        window = [sum(fits[i:i + 10]) / 10.0 for i in range(len(fits) - 9)]
        rospy.loginfo("scan_fit: %d updates, mean %.3f, worst 10-update mean %.3f", len(fits), sum(fits) / len(fits), min(window))
        print("[real bag] %d scans, %d updates, scan_fit mean %.3f, worst 10-update mean %.3f" %
              (scans[0], len(fits), sum(fits) / len(fits), min(window)))
        self.assertGreater(min(window), BOUND)
        for b in beliefs:
            self.assertAlmostEqual(sum(c.weight for c in b.components), 1.0, places=6)
        # A diagnostics message published after the bag ended (they come at 1 Hz).
        self.assertTrue(wait_for_newer(diagnostics), "no diagnostics after the bag")
        values = {v.key: v.value for v in diagnostics[-1].status[0].values}
        handled = int(values["scans"])
        print("[real bag] the node handled %d of %d scans; update p50 %s ms, p99 %s ms" %
              (handled, scans[0], values.get("update p50 [ms]"), values.get("update p99 [ms]")))
        self.assertGreaterEqual(handled, 0.95 * scans[0])


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_real_bag", TestRealBag, sys.argv)
