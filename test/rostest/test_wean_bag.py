#!/usr/bin/python3
"""rostest (wean_bag.test): the node on the real Wean Hall log, whose map is older than the log, from a
global localization before the first scan. No belief message after the first 5 s puts more than 0.9
on one place (the components within 1 m of each other) more than 2 m from the reference track
(recordings/wean_robotdata1_reference.csv, base x, y at bag time - 1.7e9 s): counted at every scan,
the same map error moved the weight to a look-alike place 6 m away and said `localized` there
(make realdata, docs/realdata.md). The node handles every scan at 2x (99%): a recovery's
global search runs 1-2 s inside the scan callback; the scans that arrive meanwhile wait in the
subscriber queue, each applied later with the odometry of its own stamp."""
import bisect
import csv
import math
import sys
import time
import unittest

import rospy
import rostest
from da_bsp_planner.msg import GmmBelief
from da_bsp_planner.waiting import wait_for_newer
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import LaserScan
from std_srvs.srv import Empty

PKG = "da_bsp_planner"
T0 = 1.7e9  # the reference's times are the bag's stamps less this


def read_reference(path):
    with open(path) as f:
        rows = [(float(r["t_s"]), float(r["x_m"]), float(r["y_m"])) for r in csv.DictReader(f)]
    return [r[0] for r in rows], rows


def reference_at(times, rows, t):
    k = bisect.bisect_left(times, t)
    if k == 0 or k >= len(times) or times[k] - times[k - 1] > 1.0:
        return None
    (t0, x0, y0), (t1, x1, y1) = rows[k - 1], rows[k]
    f = (t - t0) / (t1 - t0)
    return x0 + f * (x1 - x0), y0 + f * (y1 - y0)


def heaviest_wrong(belief, truth):
    """The weight of the heaviest place (the components within 1 m of one) more than 2 m from the truth."""
    heaviest = 0.0
    for c in belief.components:
        if math.hypot(c.mean.x - truth[0], c.mean.y - truth[1]) <= 2.0:
            continue
        mode = sum(o.weight for o in belief.components if math.hypot(o.mean.x - c.mean.x, o.mean.y - c.mean.y) <= 1.0)
        heaviest = max(heaviest, mode)
    return heaviest


class TestWeanBag(unittest.TestCase):
    def test_never_confidently_wrong(self):
        rospy.init_node("test_wean_bag")
        times, rows = read_reference(rospy.get_param("~reference"))
        beliefs, diagnostics, scans = [], [], [0, time.time()]

        def on_scan(_):
            scans[0] += 1
            scans[1] = time.time()

        rospy.Subscriber("scan", LaserScan, on_scan)
        rospy.Subscriber("belief", GmmBelief, beliefs.append)
        rospy.Subscriber("/diagnostics", DiagnosticArray, diagnostics.append)
        rospy.wait_for_service("global_localization", timeout=30.0)
        rospy.ServiceProxy("global_localization", Empty)()  # before the bag's first scan (it waits 8 s)
        deadline = time.time() + 140.0
        while time.time() < deadline and not (scans[0] > 650 and time.time() - scans[1] > 3.0):
            time.sleep(0.1)
        self.assertGreater(scans[0], 650, "the bag did not play")
        first = beliefs[0].header.stamp.to_sec() - T0
        scored, wrong, most = 0, [], 0.0
        for b in beliefs:
            t = b.header.stamp.to_sec() - T0
            truth = reference_at(times, rows, t)
            if truth is None or t < first + 5.0:
                continue
            scored += 1
            w = heaviest_wrong(b, truth)
            most = max(most, w)
            if w > 0.9:
                wrong.append((round(t, 1), round(w, 3)))
        print("[wean bag] %d scans, %d belief messages, %d scored after 5 s, %d confidently wrong %s; the most on a "
              "wrong place %.3f" % (scans[0], len(beliefs), scored, len(wrong), wrong[:5], most))
        self.assertTrue(wait_for_newer(diagnostics), "no diagnostics after the bag")
        values = {v.key: v.value for v in diagnostics[-1].status[0].values}
        print("[wean bag] the node handled %s of %d scans; update p50 %s ms, p99 %s ms"
              % (values["scans"], scans[0], values.get("update p50 [ms]"), values.get("update p99 [ms]")))
        self.assertGreater(scored, 480)
        self.assertEqual(wrong, [], "belief messages above 0.9 on a place more than 2 m from the reference (t, weight)")
        self.assertGreaterEqual(int(values["scans"]), 0.99 * scans[0])


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_wean_bag", TestWeanBag, sys.argv)
