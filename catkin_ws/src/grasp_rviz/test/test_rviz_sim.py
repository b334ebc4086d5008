#!/usr/bin/env python3
"""rviz under Xvfb with sim.rviz against the simulator: the plugins load, no display reports an error, and a
screenshot shows the gripper cloud (its brown table top) and the fingertip pressure display (viridis cells)."""
import os
import re
import shutil
import subprocess
import time
import unittest

import rospy
import rostest
from reactive_tactile.msg import PressureState
from sensor_msgs.msg import PointCloud2

PKG = "grasp_rviz"
# rviz's own words when a plugin or a display fails (pluginlib, the display factory, status errors it logs).
BASELINE_SET = "fingertip pressure: baseline set"
ERROR_PATTERNS = [r"PluginlibFactory", r"Failed to load", r"failed to load", r"The plugin for class",
                  r"\[ERROR\]", r"Segmentation fault", r"terminate called"]


def free_display():
    for n in range(90, 140):
        if not os.path.exists("/tmp/.X%d-lock" % n) and not os.path.exists("/tmp/.X11-unix/X%d" % n):
            return n
    raise RuntimeError("no free X display number in 90..139")


def classify(image):
    """Counts the pixels only the two displays draw: the gripper cloud's brown table top (r > g > b, unlike the
    interactive marker's pure red, green and blue rings and rviz's grey widgets and grid) and viridis' dark purple
    (untouched pressure cells)."""
    px = image.convert("RGB").load()
    w, h = image.size
    brown, purple = [], []
    for y in range(0, h, 2):
        for x in range(0, w, 2):
            r, g, b = px[x, y]
            if r < 200 and r - g >= 8 and g - b >= 12 and r - b >= 30:
                brown.append((x, y))
            elif b > 30 and r > 1.5 * g + 10 and b > 2.0 * g + 10 and g < 60:
                purple.append((x, y))
    return brown, purple


def bbox(points):
    if not points:
        return None
    xs, ys = zip(*points)
    return (min(xs), min(ys), max(xs), max(ys))


class RvizSim(unittest.TestCase):
    def test_plugins_load_and_displays_render(self):
        from PIL import ImageGrab  # python3-pil; imported here so a missing module fails this test, not the file

        config = rospy.get_param("~config")
        out_dir = os.path.join(os.environ.get("ROS_HOME", os.path.expanduser("~/.ros")), "grasp_rviz")
        os.makedirs(out_dir, exist_ok=True)
        shot = os.path.join(out_dir, "rviz_sim.png")
        # The displays need data: the simulator's pressure and (lazily, once rviz subscribes) the gripper cloud.
        rospy.wait_for_message("pressure", PressureState, timeout=60)

        display = free_display()
        xvfb = subprocess.Popen(["Xvfb", ":%d" % display, "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        log_path = os.path.join(out_dir, "rviz_sim.log")
        log = open(log_path, "w")
        env = dict(os.environ, DISPLAY=":%d" % display, LIBGL_ALWAYS_SOFTWARE="1", ROSCONSOLE_STDOUT_LINE_BUFFERED="1")
        rviz = None
        try:
            time.sleep(1.0)
            self.assertIsNone(xvfb.poll(), "Xvfb did not start")
            # Line-buffered output: the test reads rviz's log while it runs.
            rviz = subprocess.Popen(["stdbuf", "-oL", "rosrun", "rviz", "rviz", "-d", config, "__name:=rviz_under_test"],
                                    stdout=log, stderr=subprocess.STDOUT, env=env)
            rospy.wait_for_message("gripper_stereo/points2", PointCloud2, timeout=90)
            # The pressure display logs once when its baseline is set: from then on its cells are coloured.
            deadline = time.time() + 90
            while time.time() < deadline and BASELINE_SET not in open(log_path).read():
                self.assertIsNone(rviz.poll(), "rviz exited (code %s); see %s" % (rviz.poll(), log_path))
                time.sleep(0.5)
            self.assertIn(BASELINE_SET, open(log_path).read(), "the pressure display never set its baseline")
            cloud = purple = []
            while time.time() < deadline:
                time.sleep(3.0)
                self.assertIsNone(rviz.poll(), "rviz exited (code %s); see %s" % (rviz.poll(), log_path))
                image = ImageGrab.grab(xdisplay=":%d" % display)
                cloud, purple = classify(image)
                if len(cloud) > 300 and len(purple) > 30:
                    break
            image.save(shot)
            rospy.loginfo("screenshot %s: cloud pixels %d in %s, pressure pixels %d in %s", shot, len(cloud),
                          bbox(cloud), len(purple), bbox(purple))
            self.assertGreater(len(cloud), 300, "no gripper cloud on the screenshot %s" % shot)
            self.assertGreater(len(purple), 30, "no pressure display on the screenshot %s" % shot)
        finally:
            if rviz is not None and rviz.poll() is None:
                rviz.terminate()
                try:
                    rviz.wait(10)
                except subprocess.TimeoutExpired:
                    rviz.kill()
            xvfb.terminate()
            log.close()
        text = open(log_path).read()
        errors = [line for line in text.splitlines() if any(re.search(p, line) for p in ERROR_PATTERNS)]
        self.assertEqual(errors, [], "rviz logged errors (full log: %s)" % log_path)
        # Keep a copy next to the test results, where CI collects artefacts.
        results = os.environ.get("CATKIN_TEST_RESULTS_DIR")
        if results and os.path.isdir(results):
            shutil.copy(shot, os.path.join(results, "grasp_rviz_sim.png"))


if __name__ == "__main__":
    rospy.init_node("test_rviz_sim")
    rostest.rosrun(PKG, "rviz_sim", RvizSim)
