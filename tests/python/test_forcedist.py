"""The Python bindings as a prototyping user runs them: a series solved from
numpy gives what `forcedist solve` gives row for row, the wrench balances,
bad input raises with its place or is answered invalid_input while the rest is
solved, and switching columns come in as arrays."""
import csv
import os
import subprocess
import tempfile
import unittest

import numpy as np

import forcedist

SOURCE = os.environ["FORCEDIST_SOURCE_DIR"]
CLI = os.environ["FORCEDIST_CLI"]
DOUBLE_SUPPORT = os.path.join(SOURCE, "examples/stacks/double_support.yaml")
HAND_TOUCH = os.path.join(SOURCE, "examples/stacks/hand_touch.yaml")


def read_series(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return rows


class SeriesTest(unittest.TestCase):
    def test_a_series_from_numpy_matches_the_command_line_row_for_row(self):
        rows = read_series(os.path.join(SOURCE, "examples/motions/reaching.csv"))
        t = np.array([float(r["t"]) for r in rows])
        wrenches = np.array([[float(r[k]) for k in ("fx", "fy", "fz", "nx", "ny", "nz")] for r in rows])
        stack = forcedist.Stack(DOUBLE_SUPPORT)
        out = stack.solve_series(wrenches, t=t)
        self.assertEqual(set(out["status"]), {"optimal"})
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "cli.csv")
            subprocess.run([CLI, "solve", DOUBLE_SUPPORT, "--quiet", "--out", path], check=True)
            cli = read_series(path)
        self.assertEqual(len(cli), len(rows))
        for name in stack.contacts:
            force = out["contacts"][name]["force"]
            expected = np.array([[float(r[f"{name}.f{a}"]) for a in "xyz"] for r in cli])
            # The same solver on the same warm-start sequence: the CLI's 10 printed digits.
            np.testing.assert_allclose(force, expected, rtol=1e-8, atol=1e-7)
        # Conservation: the feet's forces (level contact frames) sum to the desired force.
        total = sum(out["contacts"][name]["force"] for name in stack.contacts)
        np.testing.assert_allclose(total, wrenches[:, :3], atol=1e-6 * np.abs(wrenches).max())
        vertices = out["contacts"]["left_foot"]["vertex_forces"]
        self.assertEqual(vertices.shape, (len(rows), 4, 3))
        np.testing.assert_allclose(vertices.sum(axis=1), out["contacts"]["left_foot"]["force"], atol=1e-9)

    def test_a_nan_row_is_invalid_input_and_the_rest_is_solved(self):
        stack = forcedist.Stack(DOUBLE_SUPPORT)
        w = np.tile([0.0, 0.0, 588.6, 0.0, -17.6, 0.0], (3, 1))
        w[1, 2] = np.nan
        out = stack.solve_series(w)
        self.assertEqual(out["status"], ["optimal", "invalid_input", "optimal"])

    def test_one_instance_at_a_time(self):
        stack = forcedist.Stack(DOUBLE_SUPPORT)
        stack.set_wrench([0, 0, 588.6], [0, -17.6, 0])
        r = stack.solve()
        self.assertEqual(r["status"], "optimal")
        self.assertLess(r["wrench_residual"], 1e-8)
        left = r["contacts"]["left_foot"]
        # The CoP is the normal-force-weighted mean of the vertices.
        self.assertEqual(left["vertex_forces"].shape, (4, 3))
        stack.set_pose("left_foot", [0.0, 0.1, 0.0], np.eye(3))
        self.assertEqual(stack.solve()["status"], "optimal")
        # Beyond the toes: infeasible, with a certificate.
        stack.set_wrench([0, 0, 588.6], [0, -588.6 * 0.3, 0])
        r = stack.solve()
        self.assertEqual(r["status"], "infeasible")
        self.assertEqual(r["certificate"].shape, (6,))


class ErrorTest(unittest.TestCase):
    def test_bad_input_raises_with_its_place(self):
        with self.assertRaisesRegex(forcedist.ConfigError, r"<yaml>:3:\d+: contacts\[0\] \(a\)\.friction"):
            forcedist.Stack.from_yaml("contacts:\n  - {name: a, type: point, position: [0, 0, 0],\n     friction: -1}\nobjectives:\n  - {type: force_norm}\n")
        with self.assertRaises(forcedist.ConfigError):
            forcedist.Stack(os.path.join(SOURCE, "no/such/stack.yaml"))
        stack = forcedist.Stack(DOUBLE_SUPPORT)
        with self.assertRaisesRegex(KeyError, "no contact 'elbow'"):
            stack.set_pose("elbow", [0, 0, 0])
        with self.assertRaisesRegex(ValueError, r"shape \(N, 6\) or \(N, 9\), got \(2, 5\)"):
            stack.solve_series(np.zeros((2, 5)))
        with self.assertRaisesRegex(ValueError, "not switchable"):
            stack.set_active("left_foot", False)


class SwitchingTest(unittest.TestCase):
    def test_active_arrays_make_and_break_a_contact(self):
        rows = read_series(os.path.join(SOURCE, "examples/motions/hand_touch.csv"))
        t = np.array([float(r["t"]) for r in rows])
        w = np.array([[float(r[k]) for k in ("fx", "fy", "fz", "nx", "ny", "nz")] for r in rows])
        active = np.array([r["right_hand.active"] == "1" for r in rows])
        out = forcedist.Stack(HAND_TOUCH).solve_series(w, t=t, active={"right_hand": active})
        self.assertEqual(set(out["status"]), {"optimal"})
        hand = out["contacts"]["right_hand"]
        off = [p == "off" for p in hand["phase"]]
        self.assertTrue(np.all(hand["force"][off] == 0.0))  # exactly nothing
        self.assertTrue(np.all(~np.asarray(off)[(t > 0.75) & (t < 1.45)]))
        # The ramp: 150 N over 0.2 s, 7.5 N per 10 ms row at most.
        self.assertLessEqual(np.abs(np.diff(hand["normal_force"])).max(), 7.5 + 1e-6)
        self.assertGreater(hand["normal_force"].max(), 30.0)


if __name__ == "__main__":
    unittest.main()
