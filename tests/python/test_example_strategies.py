"""The Python example strategies (examples/strategies/) against a fake
harness (fake_harness.py) that speaks the protocol's harness side: what they
answer, that they answer it as the protocol says, and that their randomness
comes from the trial's seed alone. oacbench's own end-to-end tests run them
through the real harness (tests/e2e/test_example_strategies_cli.cpp).

Run: python3 -m unittest tests/python/test_example_strategies.py (from the
source folder), with Debian's python3, python3-numpy and python3-opencv."""

import os
import shutil
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import fake_harness as fh  # noqa: E402

EXAMPLES = os.path.join(os.path.dirname(os.path.dirname(HERE)), "examples", "strategies")


def start(script, folder):
    return fh.FakeHarness([sys.executable, os.path.join(EXAMPLES, script)], cwd=folder)


class TempFolder(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="oacbench_test_examples_")

    def tearDown(self):
        shutil.rmtree(self.folder, ignore_errors=True)


class RandomGrasps(TempFolder):
    def grasps_of(self, seed, cycles=2):
        harness = start("random_grasps.py", self.folder)
        harness.begin_trial(0, seed)
        out = [harness.observe(fh.observe_message(0, cycle, {}, None)) for cycle in range(cycles)]
        harness.end_trial(0)
        self.assertEqual(harness.close(), 0, harness.stderr())
        return out

    def test_hello_names_it(self):
        harness = start("random_grasps.py", self.folder)
        self.assertEqual(harness.hello["name"], "random_grasps")
        self.assertEqual(harness.close(), 0)

    def test_grasps_are_in_the_thesis_box_and_are_rotations(self):
        cycles = self.grasps_of(2 ** 64 - 1)  # the largest seed the harness sends
        grasps = cycles[0] + cycles[1]
        self.assertEqual(len(cycles[0]), 200)
        closing = 0
        for g in grasps:
            p = np.array(g["position"])
            self.assertTrue(np.all(p >= [0.2, -0.7, -0.3]) and np.all(p <= [0.7, 0.7, 0.0]), p)
            self.assertTrue(fh.is_rotation(g["rotation"]), g["rotation"])
            closing += g["grasp_type"] == "closing"
            self.assertEqual(g["opening"], 0.068 if g["grasp_type"] == "closing" else 0.0)
        self.assertGreater(closing / len(grasps), 0.7)
        self.assertLess(closing / len(grasps), 0.9)
        # Uniform on SO(3): the approach directions cover the sphere (mean near 0).
        z = np.array([np.array(g["rotation"])[:, 2] for g in grasps])
        self.assertLess(np.linalg.norm(z.mean(axis=0)), 0.15)

    def test_the_trials_seed_alone_sets_its_grasps(self):
        first = self.grasps_of(1234567890123)
        again = self.grasps_of(1234567890123)
        other = self.grasps_of(1234567890124)
        self.assertEqual(first, again)
        self.assertNotEqual(first[0], other[0])
        self.assertNotEqual(first[0], first[1])  # cycles draw on

    def test_a_trial_begins_afresh_in_the_same_process(self):
        harness = start("random_grasps.py", self.folder)
        harness.begin_trial(0, 99)
        a = harness.observe(fh.observe_message(0, 0, {}, None))
        harness.observe(fh.observe_message(0, 1, {}, None))
        harness.end_trial(0)
        harness.begin_trial(1, 99)  # the same seed: the same grasps, whatever came before
        b = harness.observe(fh.observe_message(1, 0, {}, None))
        harness.end_trial(1)
        self.assertEqual(harness.close(), 0)
        self.assertEqual(a, b)


class TopDownStereo(TempFolder):
    BOX = {"x": 0.46, "y": 0.0, "yaw": np.deg2rad(30), "size": (0.10, 0.05, 0.06)}

    def test_grasps_the_box_from_above_across_its_narrow_side(self):
        files, camera_pose = fh.write_scene(self.folder, self.BOX)
        harness = start("top_down_stereo.py", self.folder)
        self.assertEqual(harness.hello["name"], "top_down_stereo")
        harness.begin_trial(0, 7)
        grasps = harness.observe(fh.observe_message(0, 0, files, camera_pose))
        self.assertGreater(len(grasps), 0, harness.stderr())
        scores = [g.get("score", 0) for g in grasps]
        self.assertEqual(scores, sorted(scores, reverse=True))  # ranked
        best = grasps[0]
        R = np.array(best["rotation"])
        p = np.array(best["position"])
        self.assertTrue(fh.is_rotation(R))
        self.assertEqual(best["grasp_type"], "closing")
        # Over the box's centre (stereo: within 12 mm).
        self.assertLess(np.linalg.norm(p[:2] - [self.BOX["x"], self.BOX["y"]]), 0.012, best)
        # Z_TCP down.
        self.assertGreater(-R[2, 2], 0.99)
        # Closing across the 50 mm side: X_TCP along the box's short axis (its y).
        short_axis = np.array([-np.sin(self.BOX["yaw"]), np.cos(self.BOX["yaw"]), 0])
        self.assertGreater(abs(R[:, 0] @ short_axis), np.cos(np.deg2rad(10)), R[:, 0])
        # Opened wider than 50 mm, within the PG70's 68 mm.
        self.assertGreater(best["opening"], 0.052)
        self.assertLessEqual(best["opening"], 0.068)
        # The finger ends (18 mm ahead of the TCP) between the floor and the box's top.
        tips = p[2] - 0.018
        top = fh.FLOOR_Z + self.BOX["size"][2]
        self.assertGreater(tips, fh.FLOOR_Z + 0.005)
        self.assertLess(tips, top - 0.01)
        # Asked again in the cycle (none was executable), it has nothing more.
        more = harness.observe(fh.observe_message(0, 0, files, camera_pose, batch=1))
        self.assertEqual(more, [])
        harness.outcome({"trial": 0, "attempt": 0, "cycle": 0, "rank": 0, "label": best.get("label", ""),
                         "outcome": "success", "finger_distance": 0.05, "finger_distance_home": 0.05,
                         "ft_peak_force": 2.0, "ft_peak_torque": 0.1})
        harness.end_trial(0)
        self.assertEqual(harness.close(), 0, harness.stderr())

    def test_a_box_too_wide_for_the_gripper_gets_no_grasp(self):
        wide = dict(self.BOX, size=(0.12, 0.09, 0.06))
        files, camera_pose = fh.write_scene(self.folder, wide)
        harness = start("top_down_stereo.py", self.folder)
        harness.begin_trial(0, 7)
        self.assertEqual(harness.observe(fh.observe_message(0, 0, files, camera_pose)), [])
        self.assertEqual(harness.close(), 0)

    def test_an_empty_floor_gets_no_grasp(self):
        files, camera_pose = fh.write_scene(self.folder, dict(self.BOX, x=5.0))  # out of sight
        harness = start("top_down_stereo.py", self.folder)
        harness.begin_trial(0, 7)
        self.assertEqual(harness.observe(fh.observe_message(0, 0, files, camera_pose)), [])
        self.assertEqual(harness.close(), 0)


class SharedModule(TempFolder):
    def test_a_nan_is_refused_before_it_reaches_the_harness(self):
        sys.path.insert(0, EXAMPLES)
        import oacstrategy as oac
        with self.assertRaises(ValueError):
            oac.grasp([0.4, float("nan"), 0.1], oac.TOP_DOWN)
        g = oac.grasp(np.array([0.4, 0.0, 0.1]), oac.TOP_DOWN, score=np.float32(0.5), label="x")
        fh.check_grasp(g, "g")
        self.assertEqual(g["rotation"], oac.TOP_DOWN.tolist())

    def test_top_down_closes_along_its_angle_with_the_fingers_down(self):
        sys.path.insert(0, EXAMPLES)
        import oacstrategy as oac
        for angle in (0.0, 0.7, np.pi / 2, -2.0):
            R = oac.top_down(angle)
            self.assertTrue(fh.is_rotation(R))
            np.testing.assert_allclose(R[:, 0], [np.cos(angle), np.sin(angle), 0], atol=1e-12)
            np.testing.assert_allclose(R[:, 2], [0, 0, -1], atol=1e-12)
        np.testing.assert_allclose(oac.top_down(0.0), oac.TOP_DOWN)

    def test_calibration_reads_the_harness_file(self):
        sys.path.insert(0, EXAMPLES)
        import oacstrategy as oac
        files, pose = fh.write_scene(self.folder, TopDownStereo.BOX)
        cal = oac.Calibration(files["calibration"])
        self.assertEqual(cal.image_size, (1024, 768))
        self.assertAlmostEqual(cal.T[0, 0], -0.12)
        np.testing.assert_allclose(cal.t_base_left, pose["position"])
        np.testing.assert_allclose(cal.left_to_base(np.zeros((1, 3)))[0], pose["position"])


if __name__ == "__main__":
    unittest.main()
