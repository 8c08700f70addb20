#!/usr/bin/python3
"""rostest (planner_live.test): da_bsp_planner and aliased_world_sim at the four_floors start state
(the robot at the elevator of floor3). Waits are on conditions, with wall-clock timeouts."""
import math
import subprocess
import sys
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import LaserScan
from da_bsp_planner.msg import GmmBelief
from da_bsp_planner.srv import PlanAction, PlanActionRequest
from da_bsp_planner.waiting import wait_for

PKG = "da_bsp_planner"


class TestPlannerLive(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_planner_live")
        cls.beliefs = []
        rospy.Subscriber("belief", GmmBelief, cls.beliefs.append)
        rospy.wait_for_service("plan_action", 60.0)
        cls.plan = rospy.ServiceProxy("plan_action", PlanAction)
        assert wait_for(lambda: cls.beliefs, 60.0), "no belief"

    def test_0_map_is_one_of_the_floors(self):
        grids = {}
        for name in ("map", "map/floor1", "map/floor2", "map/floor3", "map/floor4"):
            rospy.Subscriber(name, OccupancyGrid, lambda m, n=name: grids.__setitem__(n, m))  # latched
        self.assertTrue(wait_for(lambda: len(grids) == 5, 30.0), "maps received: %s" % sorted(grids))
        same = [n for n in grids if n != "map" and grids[n].data == grids["map"].data and
                grids[n].info.origin.position.z == grids["map"].info.origin.position.z]
        self.assertEqual(len(same), 1, "map matches %s" % same)

    def test_1_plan_from_the_start_state_is_fwd2(self):
        res = self.plan(PlanActionRequest())
        self.assertTrue(res.success, res.message)
        self.assertEqual(res.best, "fwd_2")
        names = {e.name for e in res.scores}
        fixed = {"fwd_1", "fwd_2", "bwd_1", "turn_left", "turn_right"}
        self.assertTrue(fixed <= names, names)
        views = names - fixed  # the paths from the map (parameter viewpoints, 3)
        self.assertTrue(views and all(n.startswith("view_") for n in views), names)
        self.assertTrue(all(len(e.steps) >= 1 for e in res.scores if e.name in views))
        fwd2 = next(e for e in res.scores if e.name == "fwd_2")
        self.assertEqual(len(fwd2.predicted_path), 2)
        self.assertGreater(fwd2.eta_da, 0.9)
        self.assertLess(fwd2.truth_lost, 0.1)
        self.assertTrue(all(0.0 <= e.truth_lost <= 1.0 for e in res.scores))
        # The other primitives leave the floors ambiguous (a path from the map may not: it can reach
        # where the floors differ, at a higher control cost).
        self.assertGreater(min(e.expected_modes for e in res.scores if e.name in fixed - {"fwd_2"}), 3.0)
        self.assertEqual(len(res.belief.components), 4)
        self.assertGreater(res.planning_time, 0.0)

    def test_1b_horizon_two_scores_sequences(self):
        res = self.plan(PlanActionRequest(samples=5, horizon=2))
        self.assertTrue(res.success, res.message)
        self.assertEqual(res.horizon, 2)
        names = {e.name for e in res.scores}
        for e in res.scores:
            self.assertEqual(len(e.continuation), 1, e.name)
            self.assertIn(e.continuation[0], names)
        self.assertEqual(self.plan(PlanActionRequest(samples=5)).horizon, 1)  # the parameter's

    def test_2_bad_requests_say_why(self):
        cases = [(PlanActionRequest(primitives=["jump"]), "unknown primitive"),
                 (PlanActionRequest(samples=100000), "samples"),
                 (PlanActionRequest(samples=-1), "samples"),
                 (PlanActionRequest(horizon=9), "horizon must be"),
                 (PlanActionRequest(has_goal=True, goal_frame="moon"), "unknown frame")]
        nan_goal = PlanActionRequest(has_goal=True)
        nan_goal.goal.x = float("nan")
        cases.append((nan_goal, "not finite"))
        for req, needle in cases:
            res = self.plan(req)
            self.assertFalse(res.success, needle)
            self.assertIn(needle, res.message)
        self.assertTrue(self.plan(PlanActionRequest(primitives=["fwd_1"], samples=5)).success)

    def test_3_bad_scans_are_dropped_and_the_belief_stays_valid(self):
        # Every bad scan raises the diagnostics' dropped counter, and the node goes on: a newer belief
        # comes after them (from the simulator's good scans), valid.
        diagnostics = []
        rospy.Subscriber("/diagnostics", DiagnosticArray, diagnostics.append)
        pub = rospy.Publisher("scan", LaserScan, queue_size=10)
        wait_for(lambda: pub.get_num_connections() > 0 and diagnostics, 10.0)
        dropped = lambda: int({v.key: v.value for v in diagnostics[-1].status[0].values}["dropped"])
        before = dropped()
        bad = LaserScan()
        bad.header.frame_id = "laser"
        bad.angle_min, bad.angle_max, bad.angle_increment = -1.0, 1.0, 0.01
        bad.range_min, bad.range_max = 0.1, 8.0
        bad.ranges = [float("nan")] * 50  # count does not match the angles
        for _ in range(10):
            bad.header.stamp = rospy.Time.now()
            pub.publish(bad)
            time.sleep(0.02)
        wait_for(lambda: dropped() >= before + 10, 10.0)
        self.assertGreaterEqual(dropped() - before, 10, "the bad scans were not all counted as dropped")
        seen = len(self.beliefs)
        wait_for(lambda: len(self.beliefs) > seen, 10.0)
        self.assertGreater(len(self.beliefs), seen, "no belief after the bad scans")
        b = self.beliefs[-1]
        self.assertAlmostEqual(sum(c.weight for c in b.components), 1.0, places=6)
        self.assertTrue(all(math.isfinite(v) for c in b.components for v in (c.mean.x, c.mean.y, c.mean.theta)))

    def test_3b_plan_action_answers_during_100hz_scans(self):
        # Copies of a real scan at 100 Hz while a plan runs: the scans keep being handled (planning is
        # on its own queue and thread) and the plan succeeds.
        real = rospy.wait_for_message("scan", LaserScan, 30.0)
        diagnostics = []
        rospy.Subscriber("/diagnostics", DiagnosticArray, diagnostics.append)
        pub = rospy.Publisher("scan", LaserScan, queue_size=100)
        wait_for(lambda: pub.get_num_connections() > 0 and diagnostics, 10.0)
        handled = lambda: int({v.key: v.value for v in diagnostics[-1].status[0].values}["scans"])
        before = handled()
        stop = threading.Event()

        def flood():
            while not stop.is_set():
                real.header.stamp = rospy.Time.now()
                pub.publish(real)
                time.sleep(0.01)

        t = threading.Thread(target=flood)
        t.start()
        try:
            start = time.time()
            res = self.plan(PlanActionRequest(samples=50))
            took = time.time() - start
            time.sleep(2.5)  # the flood goes on, and a diagnostics message comes
        finally:
            stop.set()
            t.join()
        self.assertTrue(res.success, res.message)
        flood_seconds = took + 2.5
        self.assertGreater(handled() - before, 0.5 * 100 * flood_seconds,
                           "scans handled during the plan: %d in %.1f s" % (handled() - before, flood_seconds))

    def test_4_a_bad_parameter_stops_startup_naming_it(self):
        # The same world as the node under test: its scenario (planner_live.test) or its world file.
        where = ("scenario", rospy.get_param("/da_bsp_planner/scenario")) if rospy.has_param("/da_bsp_planner/scenario") \
            else ("world", rospy.get_param("/da_bsp_planner/world"))
        prims = rospy.get_param("/da_bsp_planner/primitives")
        # global_hypotheses and mode_switch_margin once reported the fields max_hypotheses and switch_margin.
        for name, value in (("prune_relative", 2.0), ("sigma_hit", -0.1), ("policy", "greedy"), ("global_hypotheses", 0),
                            ("mode_switch_margin", -1.0), ("laser_range_max", 0.0)):
            proc = subprocess.run(["rosrun", PKG, "da_bsp_planner", "__name:=bad_%s" % name, "_%s:=%s" % where,
                                   "_primitives:=%s" % prims, "_%s:=%s" % (name, value)],
                                  capture_output=True, text=True, timeout=60)
            self.assertNotEqual(proc.returncode, 0, name)
            self.assertIn(name, proc.stdout + proc.stderr, "the start-up error does not name %s" % name)


if __name__ == "__main__":
    rostest.rosrun(PKG, "test_planner_live", TestPlannerLive, sys.argv)
