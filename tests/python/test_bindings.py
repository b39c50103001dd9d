"""The Python bindings as a prototyping user runs them (pytest): a series
solved from numpy gives what `forcedist solve` gives row for row, the wrench
balances, bad input raises with its place or is answered invalid_input while
the rest is solved, and switching columns come in as arrays."""
import csv
import os
import subprocess

import numpy as np
import pytest

import forcedist

SOURCE = os.environ["FORCEDIST_SOURCE_DIR"]
CLI = os.environ["FORCEDIST_CLI"]
DOUBLE_SUPPORT = os.path.join(SOURCE, "examples/stacks/double_support.yaml")
HAND_TOUCH = os.path.join(SOURCE, "examples/stacks/hand_touch.yaml")
WRENCH = ("fx", "fy", "fz", "nx", "ny", "nz")


def read_series(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def series_arrays(path):
    rows = read_series(path)
    return rows, np.array([float(r["t"]) for r in rows]), np.array([[float(r[k]) for k in WRENCH] for r in rows])


def test_a_series_from_numpy_matches_the_command_line_row_for_row(tmp_path):
    rows, t, wrenches = series_arrays(os.path.join(SOURCE, "examples/motions/reaching.csv"))
    stack = forcedist.Stack(DOUBLE_SUPPORT)
    out = stack.solve_series(wrenches, t=t)
    assert set(out["status"]) == {"optimal"}
    path = tmp_path / "cli.csv"
    subprocess.run([CLI, "solve", DOUBLE_SUPPORT, "--quiet", "--out", str(path)], check=True)
    cli = read_series(path)
    assert len(cli) == len(rows)
    for name in stack.contacts:
        expected = np.array([[float(r[f"{name}.f{a}"]) for a in "xyz"] for r in cli])
        # The same solver on the same warm-start sequence, to the CLI's 10 printed digits.
        np.testing.assert_allclose(out["contacts"][name]["force"], expected, rtol=1e-8, atol=1e-7)
    # Conservation: the feet's forces (level contact frames) sum to the desired force.
    total = sum(out["contacts"][name]["force"] for name in stack.contacts)
    np.testing.assert_allclose(total, wrenches[:, :3], atol=1e-6 * np.abs(wrenches).max())
    vertices = out["contacts"]["left_foot"]["vertex_forces"]
    assert vertices.shape == (len(rows), 4, 3)
    np.testing.assert_allclose(vertices.sum(axis=1), out["contacts"]["left_foot"]["force"], atol=1e-9)


def test_a_nan_row_is_invalid_input_and_the_rest_is_solved():
    w = np.tile([0.0, 0.0, 588.6, 0.0, -17.6, 0.0], (3, 1))
    w[1, 2] = np.nan
    out = forcedist.Stack(DOUBLE_SUPPORT).solve_series(w)
    assert out["status"] == ["optimal", "invalid_input", "optimal"]


def test_one_instance_at_a_time():
    stack = forcedist.Stack(DOUBLE_SUPPORT)
    stack.set_wrench([0, 0, 588.6], [0, -17.6, 0])
    r = stack.solve()
    assert r["status"] == "optimal"
    assert r["wrench_residual"] < 1e-8
    left = r["contacts"]["left_foot"]
    assert left["vertex_forces"].shape == (4, 3)
    np.testing.assert_allclose(left["vertex_forces"].sum(axis=0), left["force"], atol=1e-9)
    stack.set_pose("left_foot", [0.0, 0.1, 0.0], np.eye(3))
    assert stack.solve()["status"] == "optimal"
    stack.set_wrench([0, 0, 588.6], [0, -588.6 * 0.3, 0])  # the ZMP beyond the toes
    r = stack.solve()
    assert r["status"] == "infeasible"
    assert r["certificate"].shape == (6,)


def test_bad_input_raises_with_its_place():
    with pytest.raises(forcedist.ConfigError, match=r"<yaml>:3:\d+: contacts\[0\] \(a\)\.friction"):
        forcedist.Stack.from_yaml(
            "contacts:\n  - {name: a, type: point, position: [0, 0, 0],\n     friction: -1}\nobjectives:\n  - {type: force_norm}\n")
    with pytest.raises(forcedist.ConfigError):
        forcedist.Stack(os.path.join(SOURCE, "no/such/stack.yaml"))
    stack = forcedist.Stack(DOUBLE_SUPPORT)
    with pytest.raises(KeyError, match="no contact 'elbow'"):
        stack.set_pose("elbow", [0, 0, 0])
    with pytest.raises(ValueError, match=r"shape \(N, 6\) or \(N, 9\), got \(2, 5\)"):
        stack.solve_series(np.zeros((2, 5)))
    with pytest.raises(ValueError, match="not switchable"):
        stack.set_active("left_foot", False)


def test_active_arrays_make_and_break_a_contact():
    rows, t, w = series_arrays(os.path.join(SOURCE, "examples/motions/hand_touch.csv"))
    active = np.array([r["right_hand.active"] == "1" for r in rows])
    out = forcedist.Stack(HAND_TOUCH).solve_series(w, t=t, active={"right_hand": active})
    assert set(out["status"]) == {"optimal"}
    hand = out["contacts"]["right_hand"]
    off = np.array([p == "off" for p in hand["phase"]])
    assert np.all(hand["force"][off] == 0.0)  # exactly nothing
    assert not np.any(off[(t > 0.75) & (t < 1.45)])
    # The ramp: 150 N over 0.2 s, 7.5 N per 10 ms row at most.
    assert np.abs(np.diff(hand["normal_force"])).max() <= 7.5 + 1e-6
    assert hand["normal_force"].max() > 30.0


def test_the_plotting_example_writes_its_figure(tmp_path):
    image = tmp_path / "hand_touch.png"
    script = os.path.join(SOURCE, "examples/python/plot_series.py")
    result = subprocess.run(
        [os.sys.executable, script, HAND_TOUCH, "--wrenches", os.path.join(SOURCE, "examples/motions/hand_touch.csv"),
         "--out", str(image)], capture_output=True, text=True, env=dict(os.environ))
    assert result.returncode == 0, result.stderr
    assert "201 rows, 201 solved" in result.stdout
    assert image.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_an_infeasibility_policy_answers_beside_the_certificate():
    text = open(DOUBLE_SUPPORT).read().replace("wrenches: ../motions/reaching.csv", "")
    stack = forcedist.Stack.from_yaml(text + "\ninfeasibility: {policy: least_violation}\n",
                                      os.path.join(SOURCE, "examples/stacks"))
    w = np.array([[0, 0, 588.6, 0, -17.6, 0], [0, 0, 588.6, 0, -588.6 * 0.3, 0]])
    out = stack.solve_series(w)
    assert out["status"] == ["optimal", "infeasible"]
    assert out["fallback_policy"] == ["", "least_violation"]
    assert abs(out["fallback_unmet_wrench"][1, 4]) > 10  # the pitch moment the feet cannot make
    assert np.isnan(out["contacts"]["left_foot"]["fallback_force"][0]).all()
    stack.set_wrench(w[1, :3], w[1, 3:])
    r = stack.solve()
    assert r["status"] == "infeasible" and r["fallback"]["policy"] == "least_violation"
    np.testing.assert_allclose(r["fallback"]["unmet_wrench"], out["fallback_unmet_wrench"][1], rtol=1e-6, atol=1e-6)
