#!/usr/bin/python3
"""rostest (real_bag.test): da_bsp_planner tracks the real robot through recordings/
macfirst_floor_take_2.bag at 5x speed: the scans keep fitting the map (scan_fit, the share of returns
within 0.2 m of an obstacle at the heaviest mode, averaged over 10 updates, never below 0.7), and the
node handles every scan. Every `pose` message puts the scan of its stamp on the map's walls: the share
of returns within 0.2 m of an obstacle at the published pose (between updates, the last update's pose
carried by the odometry to that stamp) stays high in the worst messages as on average."""
import math
import os
import sys
import time
import unittest

import numpy
import rospy
import tf2_ros
import yaml
from geometry_msgs.msg import PoseWithCovarianceStamped
from scipy import ndimage
from da_bsp_planner.waiting import wait_for_newer
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Float64
from da_bsp_planner.msg import GmmBelief

PKG = "da_bsp_planner"
BOUND = 0.7  # measured: worst 10-update mean 0.81, mean 0.88; a lost track scores far lower
POSE_FIT_P5 = 0.7  # the 5th percentile over `pose` messages of their scan's fit (measured below)


def load_distance(world_yaml):
    """The distance [m] from each cell to the nearest occupied one, the map's resolution and origin."""
    with open(world_yaml) as f:
        world = yaml.safe_load(f)
    map_yaml = os.path.expandvars(world["floors"][0]["map"])
    with open(map_yaml) as f:
        m = yaml.safe_load(f)
    with open(os.path.join(os.path.dirname(map_yaml), m["image"]), "rb") as f:
        data = f.read()
    fields, pos = [], 0
    while len(fields) < 4:  # magic, width, height, maxval; comments skipped
        line_end = data.index(b"\n", pos)
        line = data[pos:line_end].split(b"#")[0]
        fields += line.split()
        pos = line_end + 1
    w, h = int(fields[1]), int(fields[2])
    img = numpy.frombuffer(data[pos:pos + w * h], dtype=numpy.uint8).reshape(h, w)
    occupancy = (255 - img) / 255.0 if not m.get("negate", 0) else img / 255.0
    occupied = occupancy > m["occupied_thresh"]
    distance = ndimage.distance_transform_edt(~occupied) * m["resolution"]
    return distance[::-1, :], m["resolution"], m["origin"]  # row 0 at the origin's y


def scan_fit(scan, pose, mount, distance, resolution, origin):
    q = pose.pose.pose.orientation
    yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
    x, y = pose.pose.pose.position.x, pose.pose.pose.position.y
    mx, my, myaw = mount
    near = total = 0
    for i, r in enumerate(scan.ranges):
        if not (scan.range_min <= r < scan.range_max):
            continue
        a = scan.angle_min + i * scan.angle_increment + myaw
        bx, by = mx + r * math.cos(a), my + r * math.sin(a)
        px, py = x + math.cos(yaw) * bx - math.sin(yaw) * by, y + math.sin(yaw) * bx + math.cos(yaw) * by
        cx, cy = int((px - origin[0]) / resolution), int((py - origin[1]) / resolution)
        total += 1
        if 0 <= cy < distance.shape[0] and 0 <= cx < distance.shape[1] and distance[cy, cx] <= 0.2:
            near += 1
    return near / float(total) if total else 0.0


class TestRealBag(unittest.TestCase):
    def test_tracks_through_the_bag(self):
        rospy.init_node("test_real_bag")
        fits, beliefs, diagnostics, scans, poses, by_stamp = [], [], [], [0, time.time()], [], {}
        tf = tf2_ros.Buffer()
        tf2_ros.TransformListener(tf)

        def on_scan(m):
            scans[0] += 1
            scans[1] = time.time()
            by_stamp[m.header.stamp.to_nsec()] = m

        rospy.Subscriber("scan", LaserScan, on_scan)
        rospy.Subscriber("scan_fit", Float64, lambda m: fits.append(m.data))
        rospy.Subscriber("belief", GmmBelief, beliefs.append)
        rospy.Subscriber("pose", PoseWithCovarianceStamped, poses.append)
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
        # The scan of each pose message's stamp at that pose.
        frame = next(iter(by_stamp.values())).header.frame_id
        t = tf.lookup_transform(rospy.get_param("/da_bsp_planner/base_frame", "base_link"), frame, rospy.Time(0), rospy.Duration(5.0))
        r = t.transform.rotation
        mount = (t.transform.translation.x, t.transform.translation.y,
                 math.atan2(2.0 * (r.w * r.z + r.x * r.y), 1.0 - 2.0 * (r.y * r.y + r.z * r.z)))
        distance, resolution, origin = load_distance(rospy.get_param("/da_bsp_planner/world"))
        pose_fits = sorted(scan_fit(by_stamp[p.header.stamp.to_nsec()], p, mount, distance, resolution, origin)
                           for p in poses if p.header.stamp.to_nsec() in by_stamp)
        self.assertGreater(len(pose_fits), 300, "pose messages with their scan")
        p5 = pose_fits[len(pose_fits) // 20]
        print("[real bag] %d pose messages: their scan's fit at the published pose: worst %.3f, 5th percentile %.3f, median %.3f"
              % (len(pose_fits), pose_fits[0], p5, pose_fits[len(pose_fits) // 2]))
        self.assertGreater(p5, POSE_FIT_P5, "pose between updates: an old pose under a new stamp?")


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_real_bag", TestRealBag, sys.argv)
