#!/usr/bin/env python3
"""Unit tests of pick_executive/experiments.py (the experiment runner's maths, scenes and reports): plain unittest,
no ROS master, no simulator.

    /usr/bin/python3 -m unittest discover -s catkin_ws/src/pick_executive/test -p 'test_experiments.py'
    /usr/bin/python3 catkin_ws/src/pick_executive/test/test_experiments.py
"""
import json
import math
import os
import random
import sys
import tempfile
import unittest

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
# The module from the source tree (before or without catkin_python_setup).
sys.path.insert(0, os.path.join(HERE, "..", "src"))
from pick_executive import experiments as ex  # noqa: E402

SCENES = os.path.join(HERE, "..", "..", "pr2_sim_bullet", "scenes")


def grid_trials(step, extent, fails=()):
    """Synthetic basin trials on the disc grid: success everywhere except at the offsets in `fails` (in steps)."""
    out = []
    for dx, dy in ex.basin_offsets(step, extent):
        key = (round(dx / step), round(dy / step))
        out.append({"offset": [dx, dy], "success": key not in fails})
    return out


class BasinTest(unittest.TestCase):
    def test_offsets_grid_and_rays(self):
        grid = ex.basin_offsets(0.02, 0.20)
        self.assertEqual(grid[0], (0.0, 0.0))
        self.assertEqual(len(grid), len(set(grid)))
        self.assertTrue(all(math.hypot(*o) <= 0.20 + 1e-9 for o in grid))
        self.assertIn((0.2, 0.0), grid)  # 0.2 / 0.02 must not lose its last step to rounding
        self.assertIn((0.14, 0.14), grid)  # 19.8 cm: inside the disc
        self.assertNotIn((0.16, 0.14), grid)
        # nearest first
        d = [math.hypot(*o) for o in grid]
        self.assertEqual(d, sorted(d))
        rays = ex.basin_offsets(0.04, 0.20, rays_only=True)
        self.assertEqual(len(rays), 1 + 8 * 5)
        self.assertAlmostEqual(max(math.hypot(*o) for o in rays), 0.20, places=4)

    def test_radius_all_success_is_complete(self):
        radii = ex.ray_radii(grid_trials(0.02, 0.20))
        for angle, _ in ex.DIRECTIONS:
            r = radii[angle]
            self.assertTrue(r["complete"])
            self.assertIsNone(r["first_failure"])
        self.assertAlmostEqual(radii[0]["radius"], 0.20)
        # the diagonal ray holds the grid's diagonal points: (0.14, 0.14) is the last inside the disc
        self.assertAlmostEqual(radii[45]["radius"], 0.14 * math.sqrt(2), places=5)
        self.assertEqual(radii[0]["points"], 11)  # centre + 10

    def test_radius_stops_at_first_hole(self):
        # A hole at 6 cm along +y, an outer failure along +x (radius 16 cm), a hole on the -x-y diagonal at
        # (-2, -2) steps, and a failure off every ray (should not matter).
        fails = {(0, 3), (9, 0), (-2, -2), (3, 1)}
        radii = ex.ray_radii(grid_trials(0.02, 0.20, fails))
        self.assertAlmostEqual(radii[90]["radius"], 0.04)
        self.assertAlmostEqual(radii[90]["first_failure"], 0.06)
        self.assertFalse(radii[90]["complete"])
        self.assertAlmostEqual(radii[0]["radius"], 0.16)
        self.assertAlmostEqual(radii[225]["radius"], 0.02 * math.sqrt(2), places=6)
        self.assertAlmostEqual(radii[270]["radius"], 0.20)  # untouched ray
        self.assertTrue(radii[270]["complete"])

    def test_radius_points_beyond_a_hole_do_not_count(self):
        trials = [{"offset": [0, 0], "success": True}, {"offset": [0.02, 0], "success": False},
                  {"offset": [0.04, 0], "success": True}]
        self.assertEqual(ex.ray_radii(trials)[0]["radius"], 0.0)

    def test_centre_failure_gives_zero_everywhere(self):
        radii = ex.ray_radii(grid_trials(0.02, 0.1, {(0, 0)}))
        self.assertTrue(all(radii[a]["radius"] == 0.0 for a, _ in ex.DIRECTIONS))

    def test_rays_mode_radius_and_polygon(self):
        trials = [{"offset": list(o), "success": math.hypot(*o) <= 0.12 + 1e-3}
                  for o in ex.basin_offsets(0.04, 0.2, rays_only=True)]
        radii = ex.ray_radii(trials)
        for angle, _ in ex.DIRECTIONS:
            self.assertAlmostEqual(radii[angle]["radius"], 0.12, places=4)
            self.assertAlmostEqual(radii[angle]["first_failure"], 0.16, places=4)
        poly = ex.radius_polygon(radii)
        self.assertEqual(len(poly), 9)
        self.assertEqual(poly[0], poly[-1])
        self.assertAlmostEqual(poly[0][0], 0.72, places=4)

    def test_basin_figure(self):
        trials = grid_trials(0.04, 0.12, {(3, 0)})
        with tempfile.TemporaryDirectory() as d:
            path = ex.plot_basin(trials, ex.ray_radii(trials), os.path.join(d, "basin.png"))
            self.assertGreater(os.path.getsize(path), 5000)


class SceneTest(unittest.TestCase):
    def test_round_trip(self):
        template = ex.load_scene_file(os.path.join(SCENES, "soup_can.yaml"))
        scene = ex.basin_scene(template, (0.04, -0.06))
        with tempfile.TemporaryDirectory() as d:
            path = ex.write_scene(os.path.join(d, "sub", "s.yaml"), scene, "a header\nsecond line")
            with open(path) as f:
                text = f.read()
            self.assertTrue(text.startswith("# a header\n# second line\n"))
            back = yaml.safe_load(text)
        self.assertEqual(back, json.loads(json.dumps(scene)))  # same numbers, plain types
        can = ex.find_object(back, "soup_can")
        self.assertAlmostEqual(can["pose"]["xyz"][0], 0.64)
        self.assertAlmostEqual(can["pose"]["xyz"][1], -0.06)
        self.assertAlmostEqual(can["pose"]["xyz"][2], 0.80)
        self.assertEqual(ex.find_object(template, "soup_can")["pose"]["xyz"], [0.6, 0.0, 0.80])  # template intact
        self.assertEqual(back["table"], template["table"])

    def test_no_negative_zero_and_rounding(self):
        text = ex.dump_scene({"objects": [{"name": "a", "pose": {"xyz": [-0.0, 1.23456789e-9, 0.1234567891]}}]})
        self.assertNotIn("-0.0", text)
        self.assertEqual(yaml.safe_load(text)["objects"][0]["pose"]["xyz"], [0.0, 0.0, 0.123457])

    def test_offset_tag(self):
        self.assertEqual(ex.offset_tag((0.04, -0.02)), "x+040_y-020")
        self.assertEqual(ex.offset_tag((0.0, 0.0)), "x+000_y+000")


class TeaboxTest(unittest.TestCase):
    def setUp(self):
        self.top = ex.load_scene_file(os.path.join(SCENES, "tea_box_top.yaml"))
        self.side = ex.load_scene_file(os.path.join(SCENES, "tea_box_side.yaml"))
        self.obstacle = ex.load_scene_file(os.path.join(SCENES, "tea_box_side_obstacle.yaml"))

    def test_bounds_and_counts(self):
        trials = ex.teabox_trials(7, 100)
        top = [t for t in trials if t["set"] == "top"]
        side = [t for t in trials if t["set"] == "side"]
        self.assertEqual((len(top), len(side)), (100, 100))
        for t in top:
            self.assertLessEqual(math.hypot(t["dx"], t["dy"]), 0.05 + 1e-12)
            self.assertTrue(0.0 <= t["yaw"] < 2 * math.pi)
            self.assertFalse(t["obstacle"])
        for t in side:
            self.assertLessEqual(abs(t["yaw"]), math.radians(30) + 1e-12)
            self.assertEqual((t["dx"], t["dy"]), (0.0, 0.0))
        self.assertEqual(sum(t["obstacle"] for t in side), 30)
        self.assertEqual(sum(t["obstacle"] for t in ex.teabox_trials(7, 10) if t["set"] == "side"), 3)
        # spread: yaws cover the circle, offsets fill the disc (not all on the rim or the centre)
        yaws = sorted(t["yaw"] for t in top)
        self.assertLess(yaws[0], 0.5)
        self.assertGreater(yaws[-1], 2 * math.pi - 0.5)
        radii = [math.hypot(t["dx"], t["dy"]) for t in top]
        self.assertTrue(any(r < 0.025 for r in radii) and any(r > 0.04 for r in radii))

    def test_reproducible_and_prefix_stable(self):
        self.assertEqual(ex.teabox_trials(3, 10), ex.teabox_trials(3, 10))
        self.assertNotEqual(ex.teabox_trials(3, 10), ex.teabox_trials(4, 10))
        # the first trials of a larger run are the same poses as a smaller run's
        small = [(t["set"], t["yaw"], t["dx"], t["dy"]) for t in ex.teabox_trials(3, 10)]
        big = ex.teabox_trials(3, 100)
        big = [(t["set"], t["yaw"], t["dx"], t["dy"]) for t in big if t["index"] < 10]
        self.assertEqual(small, big)
        # independent of the global random state
        random.seed(123)
        a = ex.teabox_trials(5, 4)
        random.seed(456)
        self.assertEqual(a, ex.teabox_trials(5, 4))

    def test_scenes(self):
        for t in ex.teabox_trials(11, 10):
            scene = ex.teabox_scene(t, self.top, self.side, self.obstacle)
            box = ex.find_object(scene, "tea_box")
            roll, pitch, yaw = box["pose"]["rpy"]
            self.assertAlmostEqual(yaw, t["yaw"])
            bottom, top = ex.object_vertical_extent(box)
            self.assertAlmostEqual(bottom, 0.75, delta=0.002)  # resting on the table, lying or upright
            if t["set"] == "top":
                # laid down on its narrow long side: 13 cm high, 16 x 7.5 cm from above (its 16 cm upright height
                # lies flat)
                self.assertAlmostEqual((roll, pitch), (0.0, 1.5707963))
                self.assertAlmostEqual(top - bottom, 0.13, delta=0.002)
                self.assertLessEqual(math.hypot(box["pose"]["xyz"][0] - 0.6, box["pose"]["xyz"][1]), 0.05 + 1e-9)
                self.assertEqual(len(scene["objects"]), 1)
            else:
                self.assertEqual(roll, 0.0)
                self.assertAlmostEqual(top - bottom, 0.16, delta=0.002)  # upright
                names = [o["name"] for o in scene["objects"]]
                self.assertEqual("soup_can" in names, t["obstacle"])
                if t["obstacle"]:  # the can never touches the turned box
                    self.assertGreater(ex.footprint_gap(box, ex.find_object(scene, "soup_can")), 0.005)
            back = yaml.safe_load(ex.dump_scene(scene))
            self.assertAlmostEqual(ex.find_object(back, "tea_box")["pose"]["rpy"][2], t["yaw"], places=5)


class GeometryTest(unittest.TestCase):
    def box(self, name, xy, size, yaw=0.0, roll=0.0):
        z = 0.75 + 0.5 * (size[1] if abs(roll) > 1 else size[2])
        return {"name": name, "shape": "box", "size": size, "pose": {"xyz": [xy[0], xy[1], z], "rpy": [roll, 0, yaw]}}

    def test_footprint_gaps(self):
        a = self.box("a", (0.6, 0.0), [0.1, 0.06, 0.1])
        b = self.box("b", (0.72, 0.0), [0.1, 0.06, 0.1])
        self.assertAlmostEqual(ex.footprint_gap(a, b), 0.02, places=9)
        c = self.box("c", (0.68, 0.0), [0.1, 0.06, 0.1], yaw=0.5)
        self.assertLess(ex.footprint_gap(a, c), 0.0)
        can = {"name": "can", "shape": "cylinder", "size": {"diameter": 0.065, "height": 0.1},
               "pose": {"xyz": [0.6, 0.1, 0.8]}}
        self.assertAlmostEqual(ex.footprint_gap(a, can), 0.1 - 0.03 - 0.0325, delta=0.0005)

    def test_vertical_extent_and_width(self):
        lying = self.box("t", (0.6, 0), [0.16, 0.075, 0.13], roll=math.pi / 2)
        lo, hi = ex.object_vertical_extent(lying)
        self.assertAlmostEqual(lo, 0.75)
        self.assertAlmostEqual(hi - lo, 0.075)
        self.assertAlmostEqual(ex.grasp_width(lying), 0.13)  # a lying tea box is 13 cm across from above
        upright = self.box("u", (0.6, 0), [0.16, 0.075, 0.13], yaw=0.7)
        self.assertAlmostEqual(ex.grasp_width(upright), 0.075)
        mug = {"name": "mug", "shape": "urdf", "file": "../objects/mug.urdf", "pose": {"xyz": [0.6, 0, 0.7975]}}
        self.assertAlmostEqual(ex.object_vertical_extent(mug)[0], 0.75)
        self.assertAlmostEqual(ex.grasp_width(mug), 0.08, delta=0.001)

    def test_check_scene_flags_problems(self):
        good = {"objects": [self.box("a", (0.6, 0.0), [0.1, 0.06, 0.1]),
                            self.box("b", (0.6, 0.08), [0.1, 0.06, 0.1])]}
        self.assertEqual(ex.check_scene(good), [])
        bad = {"objects": [self.box("a", (0.6, 0.0), [0.1, 0.06, 0.1]),
                           self.box("b", (0.6, 0.05), [0.1, 0.06, 0.1]),
                           self.box("far", (0.8, 0.0), [0.1, 0.06, 0.1]),
                           self.box("wide", (0.5, 0.0), [0.12, 0.12, 0.05])]}
        bad["objects"][0]["pose"]["xyz"][2] += 0.01
        text = "\n".join(ex.check_scene(bad))
        for word in ("a: bottom", "a and b", "far:", "wide:"):
            self.assertIn(word, text)


class PaperClutterScenesTest(unittest.TestCase):
    """The 15 scenes of the paper's clutter experiment: 8 side, 7 top, 2-9 objects each, 64 in all, on the table
    near the workspace centre, not touching, graspable; side scenes tall enough for the 6 cm side grasp."""

    def test_scenes(self):
        d = os.path.join(SCENES, "paper_clutter")
        files = sorted(f for f in os.listdir(d) if f.endswith(".yaml"))
        expected = ["side_%02d.yaml" % i for i in range(1, 9)] + ["top_%02d.yaml" % i for i in range(1, 8)]
        self.assertEqual(files, expected)
        total = 0
        for f in files:
            scene = ex.load_scene_file(os.path.join(d, f))
            objects = scene["objects"]
            self.assertTrue(2 <= len(objects) <= 9, f)
            total += len(objects)
            self.assertEqual(ex.check_scene(scene), [], f)
            if f.startswith("side_"):
                for o in objects:
                    lo, hi = ex.object_vertical_extent(o)
                    self.assertGreaterEqual(hi - lo, 0.084, "%s: %s" % (f, o["name"]))
                    self.assertEqual(o["pose"]["rpy"][:2], [0.0, 0.0], "%s: %s upright" % (f, o["name"]))
        self.assertEqual(total, 64)


def truth(**locs):
    return {n: {"xyz": [0.6, 0.0, 0.8], "location": loc} for n, loc in locs.items()}


def attempt(ok, name="SUCCESS", grasp=True):
    return {"success": ok, "error_name": name,
            "phase_names": ["MOVE_TO_PREGRASP", "SENSE", "LOCAL_SEARCH"] + (["GRASP"] if grasp else [])}


class ClutterSummaryTest(unittest.TestCase):
    def test_counts(self):
        initial = truth(a="ON_TABLE", b="ON_TABLE", c="ON_TABLE", d="ON_TABLE", gone="ELSEWHERE")
        final = truth(a="IN_BIN", b="IN_BIN", c="ELSEWHERE", d="ON_TABLE", gone="ELSEWHERE")
        attempts = [attempt(True), attempt(False, "TACTILE_FAILURE"), attempt(True), attempt(True),
                    attempt(False, "NOTHING_SEEN", grasp=False)]
        attempts[2]["phase_names"] = attempts[2]["phase_names"] * 2  # a regrasp after a miss: two GRASP phases
        s = ex.clutter_scene_summary(initial, final, attempts, "CLEARED", has_location=True)
        self.assertEqual(s["present"], 4)  # 'gone' was never on the table
        self.assertEqual((s["removed"], s["elsewhere"], s["left"]), (2, 1, 1))
        self.assertEqual(s["attempts"], 4)  # the closing look is not an attempt...
        self.assertEqual(s["successes"], 3)
        self.assertEqual(s["grasp_attempts"], 4)
        self.assertEqual(s["grasps"], 5)
        self.assertAlmostEqual(s["grasp_success_rate"], 0.75)
        self.assertAlmostEqual(s["removal_rate"], 0.5)
        # ...but with d still on the table it is the out-of-view failure
        self.assertEqual(s["failures"], {"TACTILE_FAILURE": 1, "NOTHING_SEEN (objects left)": 1})

    def test_cleared_table_closing_look_is_no_failure(self):
        initial = truth(a="ON_TABLE", b="ON_TABLE")
        final = truth(a="IN_BIN", b="IN_BIN")
        s = ex.clutter_scene_summary(initial, final, [attempt(True), attempt(True),
                                                      attempt(False, "NO_VIABLE_GRASP", grasp=False)], "CLEARED")
        self.assertEqual((s["attempts"], s["successes"], s["failures"]), (2, 2, {}))
        self.assertEqual(s["grasp_success_rate"], 1.0)

    def test_other_stops_keep_the_last_attempt(self):
        initial = truth(a="ON_TABLE")
        s = ex.clutter_scene_summary(initial, truth(a="ON_TABLE"), [attempt(False, "MOTION_BLOCKED"),
                                                                    attempt(False, "NOTHING_SEEN", False)],
                                     "TOO_MANY_FAILURES")
        self.assertEqual(s["attempts"], 2)
        self.assertEqual(s["failures"], {"MOTION_BLOCKED": 1, "NOTHING_SEEN": 1})
        self.assertEqual(s["successes"], 0)

    def test_fallback_without_location(self):
        initial = ex.truth_snapshot(["a", "b"], [[0.6, 0.0, 0.8], [0.6, 0.1, 0.8]])
        final = ex.truth_snapshot(["a", "b"], [[0.6, -0.65, 0.35], [0.6, 0.1, 0.8]])
        self.assertEqual(initial["a"]["location"], "ON_TABLE")
        self.assertEqual(final["a"]["location"], "OFF_TABLE")
        s = ex.clutter_scene_summary(initial, final, [attempt(True)], "MAX_ATTEMPTS", has_location=False)
        self.assertEqual((s["present"], s["removed"], s["left"]), (2, 1, 1))

    def test_totals(self):
        s1 = ex.clutter_scene_summary(truth(a="ON_TABLE", b="ON_TABLE"), truth(a="IN_BIN", b="ON_TABLE"),
                                      [attempt(True), attempt(False, "DROPPED_AFTER_LIFT")], "TOO_MANY_FAILURES")
        s2 = ex.clutter_scene_summary(truth(c="ON_TABLE"), truth(c="IN_BIN"), [attempt(True)], "MAX_ATTEMPTS")
        t = ex.clutter_totals([s1, s2])
        self.assertEqual((t["present"], t["removed"], t["attempts"], t["successes"], t["scenes"]), (3, 2, 3, 2, 2))
        self.assertAlmostEqual(t["removal_rate"], 2 / 3)
        self.assertEqual(t["failures"], {"DROPPED_AFTER_LIFT": 1})

    def test_truth_helpers(self):
        before = ex.truth_snapshot(["can", "box"], [[0.6, 0, 0.8], [0.6, 0.1, 0.8]], [0, 0])
        after = ex.truth_snapshot(["can", "box"], [[0.6, 0, 0.9], [0.6, 0.1, 0.8]], [2, 0])
        self.assertTrue(ex.lifted(before, after, "can"))
        self.assertFalse(ex.lifted(before, after, "box"))
        self.assertEqual(ex.objects_left_table(before, after), ["can"])
        fell = ex.truth_snapshot(["can", "box"], [[0.6, 0, 0.03], [0.6, 0.1, 0.8]], [2, 0])
        self.assertFalse(ex.lifted(before, fell, "can"))  # off the table, but down on the floor

    def test_code_names(self):
        class Result:
            SUCCESS = 0
            NOTHING_SEEN = 1
            success = True
            error_code = 5

        self.assertEqual(ex.code_names(Result), {0: "SUCCESS", 1: "NOTHING_SEEN"})
        self.assertEqual(ex.count_successes([{"success": True}, {"success": False},
                                             {"success": False, "error_name": "SCENE_INVALID"}]), (1, 2))

    def test_teabox_target(self):
        self.assertTrue(ex.teabox_target_met(10, 10))
        self.assertFalse(ex.teabox_target_met(9, 10))  # the paper's set: all of them
        self.assertTrue(ex.teabox_target_met(98, 100))  # the randomised run: at least 98 %
        self.assertFalse(ex.teabox_target_met(97, 100))
        self.assertFalse(ex.teabox_target_met(0, 0))


class TextTest(unittest.TestCase):
    def test_markdown_table(self):
        text = ex.markdown_table(["a", "b|c"], [[1, "x|y"], [2.5, "two\nlines"]], ["l", "r"])
        lines = text.splitlines()
        self.assertEqual(lines[0], "| a | b\\|c |")
        self.assertEqual(lines[1], "|:---|---:|")
        self.assertEqual(lines[2], "| 1 | x\\|y |")
        self.assertEqual(lines[3], "| 2.5 | two lines |")
        for line in lines:  # every row has the same number of unescaped pipes
            self.assertEqual(line.replace("\\|", "").count("|"), 3)
        with self.assertRaises(ValueError):
            ex.markdown_table(["a"], [[1, 2]])

    def test_numbers(self):
        self.assertEqual(ex.pct(56, 64), "87.5 %")
        self.assertEqual(ex.pct(1, 0), "-")
        self.assertEqual(ex.fmt_duration(65), "1m05s")
        self.assertEqual(ex.fmt_duration(3720), "1h02m")
        self.assertEqual(ex.fmt_duration(9.94), "9.9s")
        self.assertAlmostEqual(ex.eta([10, 20], 2, 5), 45.0)
        self.assertIsNone(ex.eta([], 0, 5))
        self.assertEqual(len(ex.shorten("x" * 200, 50)), 50)

    def test_machine_and_header(self):
        m = ex.machine_info()
        self.assertGreaterEqual(m["nproc"], 1)
        self.assertTrue(m["cpu_model"])
        head = ex.report_header("T", "rosrun pick_executive run_experiments basin --rays", m, 75.0, {"k": "v"})
        self.assertIn("rosrun pick_executive run_experiments basin --rays", head)
        self.assertIn("1m15s", head)
        self.assertIn("| k | v |", head)


class ImageTest(unittest.TestCase):
    def test_debayer(self):
        import numpy as np

        raw = np.zeros((4, 6), dtype=np.uint8)
        raw[0::2, 0::2] = 10  # B
        raw[0::2, 1::2] = 100  # G
        raw[1::2, 0::2] = 102  # G
        raw[1::2, 1::2] = 250  # R
        rgb = ex.debayer_bggr8(raw)
        self.assertEqual(rgb.shape, (2, 3, 3))
        self.assertEqual(tuple(rgb[1, 2]), (250, 101, 10))

    def test_cloud_and_quaternion(self):
        import numpy as np

        pts = np.array([[1, 2, 3, 0], [np.nan, 0, 0, 0], [4, 5, 6, 0]], dtype="<f4")
        xyz = ex.cloud_xyz(pts.tobytes(), 16, [0, 4, 8], 3)
        self.assertEqual(xyz.tolist(), [[1, 2, 3], [4, 5, 6]])
        R = ex.quaternion_matrix([0, 0, math.sin(math.pi / 4), math.cos(math.pi / 4)])  # 90 deg about z
        self.assertTrue(np.allclose(R @ [1, 0, 0], [0, 1, 0]))

    def test_figures(self):
        import numpy as np

        with tempfile.TemporaryDirectory() as d:
            cloud = np.random.RandomState(0).uniform([0.5, -0.1, 0.75], [0.7, 0.1, 0.85], (500, 3))
            grasp = {"position": [0.6, 0, 1.0], "orientation": [0, math.sin(math.pi / 4), 0, math.cos(math.pi / 4)]}
            for path in (ex.plot_cloud_with_grasp(cloud, grasp, os.path.join(d, "c.png")),
                         ex.save_rgb(np.zeros((48, 64, 3), np.uint8), os.path.join(d, "i.png"), "t"),
                         ex.plot_table(ex.load_scene_file(os.path.join(SCENES, "clutter_3.yaml")),
                                       os.path.join(d, "t.png")),
                         ex.plot_bars(["a", "b"], [("x", [1, None]), ("y", [2, 3])], os.path.join(d, "b.png"),
                                      "t", "y")):
                self.assertGreater(os.path.getsize(path), 300)


class RunnerOptionsTest(unittest.TestCase):
    """The runner's command line (the script loaded as a module; main() is not run)."""

    @classmethod
    def setUpClass(cls):
        import importlib.machinery
        import importlib.util

        path = os.path.join(HERE, "..", "scripts", "run_experiments")
        loader = importlib.machinery.SourceFileLoader("run_experiments_script", path)
        spec = importlib.util.spec_from_loader(loader.name, loader)
        cls.runner = importlib.util.module_from_spec(spec)
        loader.exec_module(cls.runner)

    def test_launch_args(self):
        parser = self.runner.build_parser()
        args = parser.parse_args(["clutter", "--scenes", "d", "--launch-arg", "friction_anchors:=false",
                                  "--launch-arg", "fused_map:=true"])
        self.assertEqual(args.launch_arg, ["friction_anchors:=false", "fused_map:=true"])
        self.assertEqual(parser.parse_args(["clutter", "--scenes", "d"]).launch_arg, [])
        for bad in ("friction_anchors=false", ":=1", "scene:=x.yaml", "real_time_factor:=2"):
            with self.assertRaises(SystemExit, msg=bad):
                parser.parse_args(["clutter", "--scenes", "d", "--launch-arg", bad])

    def test_clutter_table_with_an_invalid_scene(self):
        # A scene that cannot load (here: its object files missing) has no summary; the report still needs a row of
        # the table's width for it (the 2026-12-18 and 12-22 rtf 1 runs lost their reports to a row one cell short).
        summary = ex.clutter_scene_summary(truth(a="ON_TABLE"), truth(a="IN_BIN"), [attempt(True)], "CLEARED")
        ok = dict(scene="a.yaml", pregrasp="head", summary=summary, stop="CLEARED", stop_message="", wall_time=10.0)
        bad = dict(scene="b.yaml", pregrasp="head", summary=None, stop="SCENE_INVALID",
                   stop_message="objects[0] (mug).file: cannot open the file", wall_time=0.5)
        table, tot = self.runner.clutter_table([ok, bad])
        lines = [line for line in table.splitlines() if line.startswith("|")]
        self.assertEqual(len({line.count("|") for line in lines}), 1, table)
        self.assertIn("SCENE_INVALID", table)
        self.assertEqual((tot["scenes"], tot["present"], tot["removed"]), (1, 1, 1))


class LatencyTest(unittest.TestCase):
    LOG = [
        "[ INFO] [1766390000.1, 12.5]: pick_executive: frame to local grasp 41.6 ms (wall): 28.2 frame to cloud (the "
        "stereo chain: 10.1 to the rectified image, 15.0 to the disparity, 3.1 to the cloud), 13.4 cloud to grasp "
        "[topics: /rosout]",
        "[ INFO] [1766390001.1, 13.0]: grasp_adjust: goal prepared in 11.0 ms: 0.0 for the cloud, 0.1 tf, 4.5 "
        "conversion, 6.4 crop and normals",
        "[ INFO] [1766390002.1, 13.5]: pick_executive: frame to local grasp 60.0 ms (wall): 40.0 frame to cloud (the "
        "stereo chain: ? to the rectified image, ? to the disparity, 12.0 to the cloud), 20.0 cloud to grasp",
        "[ WARN] unrelated: frame to local grasp is mentioned here without numbers",
    ]

    def test_samples_and_missing_stages(self):
        samples = ex.latency_samples(self.LOG)
        self.assertEqual(samples["frame to local grasp"], [41.6, 60.0])
        self.assertEqual(samples["frame to rectified image"], [10.1])  # the second line's stage did not arrive
        self.assertEqual(samples["disparity to cloud"], [3.1, 12.0])
        self.assertEqual(samples["conversion (hand filter inside)"], [4.5])
        self.assertEqual(samples["cloud to local grasp"], [])

    def test_percentile_matches_linear_interpolation(self):
        self.assertEqual(ex.percentile([3.0, 1.0, 2.0], 50), 2.0)
        self.assertAlmostEqual(ex.percentile([0.0, 10.0], 90), 9.0)
        self.assertEqual(ex.percentile([5.0], 90), 5.0)
        with self.assertRaises(ValueError):
            ex.percentile([], 50)

    def test_table_and_verdict(self):
        stats = ex.latency_stats(ex.latency_samples(self.LOG))
        self.assertNotIn("cloud to local grasp", stats)
        self.assertEqual(stats["frame to local grasp"], {"n": 2, "median": 50.8, "p90": 58.2, "min": 41.6,
                                                         "max": 60.0})
        table = ex.latency_table(stats)
        self.assertIn("not met", table)
        self.assertEqual(len({line.count("|") for line in table.splitlines() if line.startswith("|")}), 1)
        met = ex.latency_table(ex.latency_stats(ex.latency_samples(self.LOG[:2])))
        self.assertIn("met by every local grasp", met)
        self.assertEqual(ex.latency_table({}), "")


if __name__ == "__main__":
    unittest.main()
