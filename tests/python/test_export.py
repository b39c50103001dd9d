"""`forcedist export` as a peer's solver reads it: every exported instance,
solved with CVXOPT's coneqp (an independent conic QP solver, Debian's
python3-cvxopt), has forcedist's optimum; forcedist's own answer satisfies the
exported constraints; infeasible instances are infeasible for CVXOPT's conelp
too; and a stack with no conic form is refused with the reason."""
import json
import os
import subprocess

import numpy as np
import pytest
from cvxopt import matrix, solvers, spmatrix

SOURCE = os.environ["FORCEDIST_SOURCE_DIR"]
CLI = os.environ["FORCEDIST_CLI"]
REACHING = os.path.join(SOURCE, "examples/motions/reaching.csv")


def every_nth_row(path, n, tmp_path):
    lines = open(path).read().splitlines()
    out = tmp_path / "series.csv"
    out.write_text("\n".join([lines[0]] + lines[1::n]) + "\n")
    return str(out)


def export(stack, series, tmp_path):
    out = tmp_path / "export.jsonl"
    subprocess.run([CLI, "export", stack, "--wrenches", series, "--out", str(out)], check=True, capture_output=True)
    lines = [json.loads(l) for l in open(out)]
    return lines[0], lines[1:]


def sparse(m):
    rows, cols = m["size"]
    return spmatrix([float(v) for v in m["values"]], m["rows"], m["cols"], (rows, cols), "d")


def dense(m):
    rows, cols = m["size"]
    a = np.zeros((rows, cols))
    a[m["rows"], m["cols"]] = m["values"]
    return a


def column(v):
    return matrix([float(e) for e in v], (len(v), 1), "d")


def cones(header):
    return {"l": header["dims"]["l"], "q": header["dims"]["q"], "s": []}


def coneqp(header, inst):
    """CVXOPT's QP solver at its default tolerances (it stops at a relative gap
    of 1e-6 and reports the gap; tighter, it often ends 'unknown')."""
    solvers.options.update({"show_progress": False, "maxiters": 200})
    return solvers.coneqp(sparse(inst["P"]), column(inst["q"]), sparse(inst["G"]), column(inst["h"]), cones(header),
                          sparse(inst["A"]), column(inst["b"]))


def feasibility(header, inst):
    """The constraints alone as CVXOPT's LP (coneqp certifies no infeasibility; conelp does)."""
    solvers.options.update({"show_progress": False, "maxiters": 200})
    return solvers.conelp(matrix(0.0, (header["n"], 1)), sparse(inst["G"]), column(inst["h"]), cones(header),
                          sparse(inst["A"]), column(inst["b"]))["status"]


def objective(inst, x):
    P = dense(inst["P"])
    return 0.5 * x @ P @ x + np.array(inst["q"]) @ x + inst["c"]


def check_constraints(header, inst, x, scale):
    """x keeps A x = b, G x ≤ h on the linear rows, and every cone."""
    assert np.abs(dense(inst["A"]) @ x - np.array(inst["b"])).max() <= 1e-7 * scale
    s = np.array(inst["h"]) - dense(inst["G"]) @ x
    l = header["dims"]["l"]
    assert s[:l].min(initial=0) >= -1e-7 * scale
    for k in range(len(header["dims"]["q"])):
        s0, s1, s2 = s[l + 3 * k: l + 3 * k + 3]
        assert np.hypot(s1, s2) - s0 <= 1e-7 * scale


@pytest.mark.parametrize("stack", ["double_support.yaml", "hands_and_feet.yaml", "double_support_pyramid.yaml",
                                   "ramp.yaml"])
def test_every_exported_instance_has_forcedists_optimum_for_cvxopt(stack, tmp_path):
    header, instances = export(os.path.join(SOURCE, "examples/stacks", stack), every_nth_row(REACHING, 100, tmp_path),
                               tmp_path)
    assert header["format"] == "forcedist-conic-qp" and header["version"] == 1
    assert len(header["variables"]) == header["n"]
    assert len(instances) == 46
    compared = 0
    for inst in instances:
        mine = inst["forcedist"]
        assert mine["status"] == "optimal", inst["line"]
        x = np.array(mine["x"])
        scale = max(1.0, np.abs(inst["b"]).max())
        check_constraints(header, inst, x, scale)
        assert objective(inst, x) == pytest.approx(mine["objective"], rel=1e-9, abs=1e-9)
        theirs = coneqp(header, inst)
        if theirs["status"] != "optimal":
            continue
        # CVXOPT's objective is within its duality gap of the optimum; forcedist's within 1e-7.
        theirs_objective = objective(inst, np.array(theirs["x"]).ravel())
        assert abs(theirs_objective - mine["objective"]) <= theirs["gap"] + 1e-7 * max(1.0, abs(mine["objective"])), \
            inst["line"]
        compared += 1
    assert compared >= 40  # CVXOPT ends 'unknown' on a few (measured: 3 of 46 on hands and feet)


def test_an_infeasible_instance_is_infeasible_for_cvxopt_too(tmp_path):
    series = tmp_path / "pull.csv"
    # The weight, then a pull (negative normal force), then a ZMP 1 m ahead of the feet.
    series.write_text("t,fx,fy,fz,nx,ny,nz\n0,0,0,600,0,-18,0\n0.001,0,0,-100,0,0,0\n0.002,0,0,600,0,-600,0\n")
    header, instances = export(os.path.join(SOURCE, "examples/stacks/double_support.yaml"), str(series), tmp_path)
    statuses = [inst["forcedist"]["status"] for inst in instances]
    assert statuses == ["optimal", "infeasible", "infeasible"]
    assert [feasibility(header, inst) for inst in instances] == ["optimal", "primal infeasible", "primal infeasible"]


def test_a_stack_with_no_conic_form_is_refused_with_the_reason(tmp_path):
    for stack, reason in [("double_support_margin.yaml", "term 'cop_margin' is not quadratic"),
                          ("table1/foot_cops.yaml", "bilinear"),
                          ("hand_touch.yaml", "switchable")]:
        result = subprocess.run([CLI, "export", os.path.join(SOURCE, "examples/stacks", stack),
                                 "--out", str(tmp_path / "x.jsonl")], capture_output=True, text=True)
        assert result.returncode == 2, stack
        assert reason in result.stderr, result.stderr
