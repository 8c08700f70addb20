#!/usr/bin/python3
"""rostest (bad_input.test): da_bsp_planner fed by this test alone (a robot standing in the two_rooms
corridor: its clock, odometry, laser mount and a real scan from two_rooms_kidnap.bag), then each bad
input of docs/bad_input.md on the wire. The node must drop it with a reason (the
diagnostics' counters rise), keep a finite belief on the map, never stamp map->odom from a bogus
stamp, and stay up. Waits are on conditions, with wall-clock timeouts."""
import copy
import math
import os
import subprocess
import sys
import threading
import time
import unittest

import rosbag
import rospy
import rostest
import tf2_ros
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseWithCovarianceStamped, TransformStamped
from std_msgs.msg import String
from nav_msgs.msg import OccupancyGrid, Odometry
from rosgraph_msgs.msg import Clock, Log
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage
from da_bsp_planner.msg import GmmBelief
from da_bsp_planner.srv import PlanAction, PlanActionRequest
from da_bsp_planner.waiting import wait_for

PKG = "da_bsp_planner"
BAG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "bags", "two_rooms_kidnap.bag")


class Feeder(threading.Thread):
    """The robot: /clock at 100 Hz (sim time from 100 s at real rate), odometry at 20 Hz, the scan at
    10 Hz, all stamped now. `odom_offset` shifts odometry's x; `hook` may replace a scan."""

    def __init__(self, scan, odom):
        super().__init__(daemon=True)
        self.scan, self.odom = scan, odom
        self.t = 100.0
        self.odom_offset = 0.0
        self.odom_covariance = None  # replaces each odometry message's pose covariance (a broken driver)
        self.after_scan = None  # f(now) -> a LaserScan to publish after each good one
        self.clock_override = None  # a rospy.Time published on /clock instead of the sim time
        self.lock = threading.Lock()
        self.clock = rospy.Publisher("/clock", Clock, queue_size=10)
        self.scan_pub = rospy.Publisher("scan", LaserScan, queue_size=10)
        self.odom_pub = rospy.Publisher("odom", Odometry, queue_size=10)

    def now(self):
        with self.lock:
            return rospy.Time.from_sec(self.t)

    def run(self):
        k = 0
        while not rospy.is_shutdown():
            with self.lock:
                self.t += 0.01
                stamp = rospy.Time.from_sec(self.t)
                offset = self.odom_offset
                covariance = self.odom_covariance
                override = self.clock_override
            self.clock.publish(Clock(clock=override or stamp))
            if k % 5 == 0:
                o = copy.deepcopy(self.odom)
                o.header.stamp = stamp
                o.pose.pose.position.x += offset
                if covariance is not None:
                    o.pose.covariance = covariance
                self.odom_pub.publish(o)
            if k % 10 == 0:
                s = copy.deepcopy(self.scan)
                s.header.stamp = stamp
                self.scan_pub.publish(s)
                if self.after_scan:
                    self.scan_pub.publish(self.after_scan(stamp))
            k += 1
            time.sleep(0.01)


class TestBadInput(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_bad_input")
        bag = rosbag.Bag(BAG)
        scan = next(m for _, m, _ in bag.read_messages(topics=["/scan"]))
        odom = next(m for _, m, _ in bag.read_messages(topics=["/odom"]))
        mount = next(m for _, m, _ in bag.read_messages(topics=["/tf_static"])).transforms[0]
        bag.close()
        cls.mount = mount
        cls.static = tf2_ros.StaticTransformBroadcaster()
        cls.static.sendTransform(mount)
        cls.beliefs, cls.diagnostics, cls.map_odom, cls.warnings = [], [], [], []
        rospy.Subscriber("belief", GmmBelief, cls.beliefs.append)
        cls.states, cls.poses = [], []
        # The node under test's, not those of the nodes test_19 and test_20 start beside it.
        ours = lambda m: m._connection_header.get("callerid") == "/da_bsp_planner"
        rospy.Subscriber("localization_state", String, lambda m: cls.states.append(m.data) if ours(m) else None)
        rospy.Subscriber("pose", PoseWithCovarianceStamped, lambda m: cls.poses.append(m) if ours(m) else None)
        rospy.Subscriber("/diagnostics", DiagnosticArray, cls.diagnostics.append)
        rospy.Subscriber("/tf", TFMessage, lambda m: cls.map_odom.extend(
            t for t in m.transforms if t.child_frame_id == "odom"))
        rospy.Subscriber("/rosout_agg", Log, lambda m: cls.warnings.append(m) if m.level >= Log.WARN and
                         m.name.endswith("da_bsp_planner") else None)
        cls.feeder = Feeder(scan, odom)
        cls.feeder.start()
        cls.scan_pub = rospy.Publisher("scan", LaserScan, queue_size=100)
        cls.odom_pub = rospy.Publisher("odom", Odometry, queue_size=100)
        cls.initialpose = rospy.Publisher("initialpose", PoseWithCovarianceStamped, queue_size=10)
        rospy.wait_for_service("plan_action", 60.0)
        cls.plan = rospy.ServiceProxy("plan_action", PlanAction)
        assert wait_for(lambda: cls.beliefs and cls.diagnostics and cls.initialpose.get_num_connections(), 60.0), "node not up"

    # --- helpers ---
    def counter(self, key):
        return int(float({v.key: v.value for v in self.diagnostics[-1].status[0].values}[key]))

    def rises(self, key, by, action, timeout=15.0):
        """Runs action(); true when the diagnostics' `key` rose by at least `by` after it."""
        before = self.counter(key)
        action()
        return wait_for(lambda: self.counter(key) >= before + by, timeout), before, self.counter(key)

    def assertRises(self, key, by, action, what):
        ok, before, after = self.rises(key, by, action)
        self.assertTrue(ok, "%s: '%s' went %d -> %d, not up by %d" % (what, key, before, after, by))

    def assertBeliefOnTheMap(self, what):
        seen = len(self.beliefs)
        self.assertTrue(wait_for(lambda: len(self.beliefs) > seen, 15.0), "%s: no belief after it (node down?)" % what)
        b = self.beliefs[-1]
        self.assertAlmostEqual(sum(c.weight for c in b.components), 1.0, places=6)
        for c in b.components:  # the two_rooms map spans (0, 0) - (14, 9)
            self.assertTrue(-1.0 <= c.mean.x <= 15.0 and -1.0 <= c.mean.y <= 10.0, "%s: a component at (%g, %g)" % (what, c.mean.x, c.mean.y))

    def assertMapOdomNotAhead(self, what, since=None):
        """No map->odom of the last 50 (or of those from index `since` on) stamped 5 s or more ahead."""
        if since is not None:
            self.assertTrue(wait_for(lambda: len(self.map_odom) > since, 15.0), "%s: no map->odom after it" % what)
        now = self.feeder.now()
        ahead = [t.header.stamp.to_sec() - now.to_sec() for t in self.map_odom[-50 if since is None else since:]]
        self.assertTrue(ahead and max(ahead) < 5.0, "%s: map->odom stamped %s s ahead" % (what, max(ahead or [0])))

    def bad_scan(self, **fields):
        s = copy.deepcopy(self.feeder.scan)
        s.header.stamp = self.feeder.now()
        for k, v in fields.items():
            setattr(s, k, v) if k != "stamp" else setattr(s.header, "stamp", v)
        return s

    def bad_odom(self, x=None, y=None, cov=None, child=None, stamp=None):
        o = copy.deepcopy(self.feeder.odom)
        o.header.stamp = stamp or self.feeder.now()
        o.pose.pose.position.x += self.feeder.odom_offset
        if x is not None:
            o.pose.pose.position.x = x
        if y is not None:
            o.pose.pose.position.y = y
        if cov is not None:
            o.pose.covariance = cov
        if child is not None:
            o.child_frame_id = child
        return o

    def pose(self, x=3.0, y=1.8, var=(0.04, 0.04, 0.01), frame="map"):
        p = PoseWithCovarianceStamped()
        p.header.frame_id = frame
        p.header.stamp = self.feeder.now()
        p.pose.pose.position.x, p.pose.pose.position.y = x, y
        p.pose.pose.orientation.w = 1.0
        cov = [0.0] * 36
        cov[0], cov[7], cov[35] = var
        p.pose.covariance = cov
        return p

    # --- the cases, one per row of docs/bad_input.md ---
    def test_01_07_scans_stamped_near_the_end_of_ros_time_or_far_ahead_are_dropped(self):
        def send():
            for secs in (4294967290, 4294967295, 4000000000, int(self.feeder.now().to_sec() + 1e6)):
                self.scan_pub.publish(self.bad_scan(stamp=rospy.Time(secs)))
        self.assertRises("dropped", 4, send, "scans stamped at the end of time / 1e6 s ahead")
        self.assertBeliefOnTheMap("far-stamped scans")
        self.assertMapOdomNotAhead("far-stamped scans")

    def test_02_15_odometry_beyond_any_robot_or_with_a_bad_covariance_is_dropped(self):
        huge = [0.0] * 36
        huge[0] = 1.797e308
        nan = [0.0] * 36
        nan[0] = float("nan")
        indefinite = [0.0] * 36
        indefinite[0], indefinite[7], indefinite[1], indefinite[6] = 0.01, 0.01, 1.0, 1.0

        def send():
            for o in (self.bad_odom(x=1e12), self.bad_odom(y=1e160), self.bad_odom(x=1.797e308), self.bad_odom(cov=huge),
                      self.bad_odom(cov=nan), self.bad_odom(cov=indefinite), self.bad_odom(child="wheel"),
                      self.bad_odom(stamp=self.feeder.now() - rospy.Duration(0.5))):
                self.odom_pub.publish(o)
                time.sleep(0.01)
        self.assertRises("dropped", 8, send, "bad odometry")
        self.assertBeliefOnTheMap("bad odometry")

    def test_03_09_bad_initial_poses_are_dropped_and_a_wide_one_is_split(self):
        grid = rospy.wait_for_message("map", OccupancyGrid, 10.0)
        wall = grid.data.index(100)
        wx = grid.info.origin.position.x + (wall % grid.info.width + 0.5) * grid.info.resolution
        wy = grid.info.origin.position.y + (wall // grid.info.width + 0.5) * grid.info.resolution

        def send():
            for p in (self.pose(var=(1e308, 1e308, 1e308)), self.pose(var=(-0.1, 0.1, 0.1)),
                      self.pose(var=(float("nan"), 0.1, 0.1)), self.pose(frame=""), self.pose(x=500.0),
                      self.pose(x=wx, y=wy)):
                self.initialpose.publish(p)
                time.sleep(0.05)
        self.assertRises("dropped", 6, send, "bad initial poses")
        self.assertBeliefOnTheMap("bad initial poses")
        # sigma 100 m, 6 m from the robot: the global hypotheses inside it find the robot; one wide
        # Gaussian at (9, 1.8) would not.
        seen = len(self.beliefs)
        self.initialpose.publish(self.pose(x=9.0, var=(1e4, 1e4, 0.01)))

        def found():
            b = self.beliefs[-1]
            top = max(b.components, key=lambda c: c.weight)
            return len(self.beliefs) > seen and math.hypot(top.mean.x - 3.0, top.mean.y - 1.8) < 0.5 and top.covariance[0] < 1.0
        self.assertTrue(wait_for(found, 15.0), "a 100 m initial pose did not find the robot: %s" % self.beliefs[-1].components)
        # Back to the start, for the cases below.
        seen = len(self.beliefs)
        self.initialpose.publish(self.pose())
        self.assertTrue(wait_for(lambda: len(self.beliefs) > seen and len(self.beliefs[-1].components) == 1, 15.0))

    def test_04_10_plan_requests_beyond_the_caps_or_off_the_map_are_refused_fast(self):
        start = time.time()
        res = self.plan(PlanActionRequest(primitives=["fwd_2"] * 1000, samples=500))
        self.assertLess(time.time() - start, 5.0)
        self.assertFalse(res.success)
        self.assertIn("too many primitives", res.message)
        res = self.plan(PlanActionRequest(primitives=["fwd_2"] * 60, samples=500))
        self.assertFalse(res.success)
        self.assertIn("max_plan_updates", res.message)
        far = PlanActionRequest(has_goal=True)
        far.goal.x = 1e300
        res = self.plan(far)
        self.assertFalse(res.success)
        self.assertIn("outside the map", res.message)
        res = self.plan(PlanActionRequest(samples=5))
        self.assertTrue(res.success, res.message)
        self.assertTrue(all(math.isfinite(e.J) for e in res.scores))

    def test_05_a_1km_odometry_jump_is_a_kidnap_not_a_belief_1km_off(self):
        def jump():
            with self.feeder.lock:
                self.feeder.odom_offset += 1000.0
        self.assertRises("odometry jumps", 1, jump, "a 1 km odometry jump")
        self.assertTrue(wait_for(lambda: self.counter("recoveries") >= 1, 15.0), "the jump was not treated as a kidnap")
        self.assertBeliefOnTheMap("a 1 km odometry jump")

    def test_08_a_stale_scan_after_each_good_one_is_dropped_quietly(self):
        jumps = self.counter("time jumps")
        warned = len(self.warnings)
        self.feeder.after_scan = lambda now: self.bad_scan(stamp=now - rospy.Duration(10.5))
        try:
            ok, before, after = self.rises("dropped", 20, lambda: None, 20.0)
        finally:
            self.feeder.after_scan = None
        self.assertTrue(ok, "stale scans dropped: %d -> %d" % (before, after))
        self.assertEqual(self.counter("time jumps"), jumps, "a stale scan reset the belief")
        stale = [w for w in self.warnings[warned:] if "stamped" in w.msg or "older" in w.msg]
        self.assertLessEqual(len(stale), 8, "unthrottled warnings: %d in ~2 s of stale scans" % len(stale))

    def test_13_14_the_laser_model_follows_the_scans_layout_and_mount(self):
        # A first (or any) scan of 1 beam does not fix the layout for ever; 100000 beams are refused.
        one = self.bad_scan(angle_min=0.0, angle_max=0.0, ranges=[2.0])
        self.assertRises("laser changes", 2, lambda: self.scan_pub.publish(one), "a 1-beam scan, then the real ones")
        huge = self.bad_scan(angle_increment=math.pi / 100000, angle_min=-math.pi / 2,
                             angle_max=-math.pi / 2 + 99999 * math.pi / 100000, ranges=[3.0] * 100000)
        self.assertRises("dropped", 1, lambda: self.scan_pub.publish(huge), "a 100000-beam scan")
        # A new mount is taken up.
        moved = copy.deepcopy(self.mount)
        moved.transform.translation.x = 0.3
        self.assertRises("laser changes", 1, lambda: self.static.sendTransform(moved), "a new laser mount")
        self.assertRises("laser changes", 1, lambda: self.static.sendTransform(self.mount), "the mount restored")
        res = self.plan(PlanActionRequest(samples=5))
        self.assertTrue(res.success, res.message)

    def test_15_time_jumping_back_resets_to_the_start_belief(self):
        def back():
            with self.feeder.lock:
                self.feeder.t -= 50.0
        self.assertRises("time jumps", 1, back, "the clock going back 50 s")
        seen = len(self.beliefs)
        self.assertTrue(wait_for(lambda: len(self.beliefs) > seen, 15.0))
        b = self.beliefs[-1]
        self.assertEqual(len(b.components), 1)
        self.assertAlmostEqual(b.components[0].mean.x, 3.0, delta=0.3)
        self.assertAlmostEqual(b.components[0].mean.y, 1.8, delta=0.3)

    def test_16_wrong_typed_parameters_stop_startup_naming_them(self):
        world = rospy.get_param("/da_bsp_planner/world")
        prims = rospy.get_param("/da_bsp_planner/primitives")
        for name, value in (("sigma_hit", "abc"), ("update_min_d", "fast"), ("max_beams", 2.5),
                            ("initial_components", [{"x": 3.0, "y": 1.8, "floor": 1.7}])):
            node = "bad_type_%s" % name
            rospy.set_param("/%s/world" % node, world)
            rospy.set_param("/%s/primitives" % node, prims)
            rospy.set_param("/%s/%s" % (node, name), value)
            proc = subprocess.run(["rosrun", PKG, "da_bsp_planner", "__name:=%s" % node],
                                  capture_output=True, text=True, timeout=60)
            self.assertNotEqual(proc.returncode, 0, name)
            out = proc.stdout + proc.stderr
            self.assertIn(name, out, "the start-up error does not name %s: %s" % (name, out[-300:]))

    # --- the clock at its ends, absurd files and parameters, a look-alike kidnap ---
    def test_17_r2_1_one_clock_at_the_end_of_ros_time_then_the_normal_clock(self):
        def end_of_time():  # 0.3 s of /clock at secs 4294967295 (odometry and scans go on at the normal clock)
            with self.feeder.lock:
                self.feeder.clock_override = rospy.Time(4294967295)
            time.sleep(0.3)
            with self.feeder.lock:
                self.feeder.clock_override = None
        self.assertRises("time jumps", 2, end_of_time, "a /clock at secs 4294967295 (forward, then back)")
        self.assertBeliefOnTheMap("a /clock at the end of ROS time")
        self.assertMapOdomNotAhead("a /clock at the end of ROS time", since=len(self.map_odom))

    def test_18_r2_2_10_the_clock_and_every_stamp_jumping_70_years_ahead_and_back(self):
        def ahead():
            with self.feeder.lock:
                self.feeder.t += 2.3e9
        self.assertRises("time jumps", 1, ahead, "the clock and stamps +70 years")
        self.assertBeliefOnTheMap("the clock +70 years")
        self.assertMapOdomNotAhead("the clock +70 years", since=len(self.map_odom))

        def back():
            with self.feeder.lock:
                self.feeder.t -= 2.3e9
        self.assertRises("time jumps", 1, back, "the clock and stamps back 70 years")
        self.assertBeliefOnTheMap("the clock back 70 years")

    def test_21_r2_9_an_initial_pose_whose_z_is_no_floors_elevation_is_dropped(self):
        p = self.pose(x=9.0)
        p.pose.pose.position.z = 6.0  # two_rooms has one floor, at 0 m (four_floors' floor3 is at 6 m)
        seen = len(self.beliefs)
        self.assertRises("dropped", 1, lambda: self.initialpose.publish(p), "an initialpose at z 6 m")
        self.assertTrue(wait_for(lambda: len(self.beliefs) > seen, 15.0))
        top = max(self.beliefs[-1].components, key=lambda c: c.weight)
        self.assertGreater(abs(top.mean.x - 9.0), 1.0, "the pose at z 6 m was taken on floor 0")

    def run_node(self, name, params, remaps=(), timeout=60):
        """A second planner node `name` with `params`, in the namespace /isolated (its topics and
        services there: one that exits must not take the global services of the node under test with
        it); returns (return code or None if it ran past `timeout`, its output)."""
        for k in ("world", "primitives"):
            rospy.set_param("/isolated/%s/%s" % (name, k), rospy.get_param("/da_bsp_planner/%s" % k))
        for k, v in params.items():
            rospy.set_param("/isolated/%s/%s" % (name, k), v)
        proc = subprocess.Popen(["rosrun", PKG, "da_bsp_planner", "__ns:=/isolated", "__name:=%s" % name] + list(remaps),
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        try:
            out, _ = proc.communicate(timeout=timeout)
            return proc.returncode, out
        except subprocess.TimeoutExpired:
            proc.send_signal(2)
            out, _ = proc.communicate(timeout=20)
            return None, out

    def test_19_r2_3_a_fresh_node_before_the_first_clock_gets_odometry_1s_then_4294800000s(self):
        odom = rospy.Publisher("/fresh/odom", Odometry, queue_size=10)
        result = {}

        def run():
            result["rc"], result["out"] = self.run_node("fresh_clock", {}, ["/clock:=/fresh/clock", "odom:=/fresh/odom",
                                                                               "scan:=/fresh/scan"], timeout=20)
        t = threading.Thread(target=run)
        t.start()
        self.assertTrue(wait_for(lambda: odom.get_num_connections() > 0, 30.0), "the fresh node did not subscribe")
        for secs in (1, 4294800000, 2):
            o = copy.deepcopy(self.feeder.odom)
            o.header.stamp = rospy.Time(secs)
            odom.publish(o)
            time.sleep(0.2)
        t.join()
        self.assertIsNone(result["rc"], "the fresh node exited (%s): %s" % (result["rc"], result["out"][-400:]))

    def test_20_r2_4_5_11_absurd_time_parameters_and_frames_stop_startup_naming_them(self):
        for name, value in (("max_stamp_offset", 1e10), ("transform_tolerance", 3e9), ("transform_tolerance", 1e6),
                            ("odom_frame", "base_link"), ("diagnostic_period", 0.0)):
            rc, out = self.run_node("bad_%s" % name, {name: value}, timeout=15)
            self.assertIsNotNone(rc, "%s %s was accepted (the node ran)" % (name, value))
            self.assertNotEqual(rc, 0, name)
            self.assertIn(name, out, "the start-up error does not name %s: %s" % (name, out[-300:]))


    def test_22_r2_12_seconds_without_usable_odometry_are_not_localized(self):
        # Odometry with a NaN covariance for 3 s while scans keep coming: every message is dropped, and
        # past odom_timeout (1 s) the belief's covariance grows with the gap, so the state leaves
        # `localized`; usable odometry again, and the next scan updates and tightens it.
        self.initialpose.publish(self.pose())  # where the feeder's robot stands
        self.assertTrue(wait_for(lambda: self.states and self.states[-1] == "localized", 30.0),
                        "not localized before the gap: %s" % self.states[-3:])
        nan = [0.0] * 36
        nan[0] = float("nan")
        with self.feeder.lock:
            self.feeder.odom_covariance = nan
        try:
            left = wait_for(lambda: self.states[-1] != "localized", 3.0)
            gap = wait_for(lambda: float({v.key: v.value for v in self.diagnostics[-1].status[0].values}.get("odometry gap [s]", 0)) > 1.0, 3.0)
            sigma = self.poses[-1].pose.covariance[0] ** 0.5
        finally:
            with self.feeder.lock:
                self.feeder.odom_covariance = None
        self.assertTrue(left, "still localized after 3 s without usable odometry: %s" % self.states[-3:])
        self.assertTrue(gap, "no 'odometry gap [s]' above 1 s in /diagnostics")
        self.assertGreater(sigma, 0.5, "pose sigma x %.3f m after 3 s of unseen motion" % sigma)
        self.assertTrue(wait_for(lambda: self.states[-1] == "localized", 20.0),
                        "not localized again after odometry came back: %s" % self.states[-3:])
        self.assertBeliefOnTheMap("odometry back after a gap")


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_bad_input", TestBadInput, sys.argv)
