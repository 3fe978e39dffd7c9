"""The trajectory optimiser (eapf-trajopt, through its JSON example) against
toppra (time-optimal) and ruckig (jerk-limited) on the paper's straight move,
and against the closed form T* = (5C/λ)^(1/6)."""

import math

import numpy as np
import pytest

import compare_trajectories as ct  # scripts/compare_trajectories.py


@pytest.fixture(scope="module")
def binary():
    return ct.build_binary()


@pytest.fixture(scope="module")
def straight():
    return ct.straight_path()


def test_toppra_time_optimum_matches_bang_bang(straight):
    # Joint 1 is acceleration-limited: T = 2·sqrt(1.5/50) (notes: 0.3464 s).
    r = ct.run_toppra(straight, ct.PAPER_VELOCITY, ct.PAPER_ACCELERATION)
    assert r["duration"] == pytest.approx(2 * math.sqrt(1.5 / 50), rel=2e-3)


def test_closed_form_optimum_and_exact_jerk(binary, straight):
    c = 720.0 * float(np.sum(ct.GOAL**2))
    lambdas = [0.1, 1.0, 10.0, 100.0, 1e4]
    res = ct.run_optimiser(binary, straight, ct.PAPER_VELOCITY, ct.PAPER_ACCELERATION, lambdas, samples=4001)
    for lam, r in zip(lambdas, res):
        t_star = (5 * c / lam) ** (1 / 6)
        assert not r["limits_active"]
        assert r["duration"] == pytest.approx(t_star, rel=1e-6)
        # Independent check of the exact (Gram matrix) jerk integral: trapezoid
        # rule over the sampled jerk.
        t = np.array(r["t"])
        jerk2 = np.sum(np.array(r["qddd"]) ** 2, axis=1)
        assert np.trapezoid(jerk2, t) == pytest.approx(r["jerk_integral"], rel=1e-5)
        assert r["jerk_integral"] == pytest.approx(c / t_star**5, rel=1e-5)


@pytest.mark.parametrize("limits", ["paper", "gen3"])
def test_never_faster_than_time_optimal_and_close_to_it_for_huge_lambda(binary, straight, limits):
    v, a = (ct.PAPER_VELOCITY, ct.PAPER_ACCELERATION) if limits == "paper" else (ct.GEN3_VELOCITY, ct.GEN3_ACCELERATION)
    t_opt = ct.run_toppra(straight, v, a)["duration"]
    res = ct.run_optimiser(binary, straight, v, a, ct.LAMBDAS, samples=4001)
    for r in res:
        assert r["duration"] > t_opt * (1 - 2e-3)
        # Sampled limits never exceeded.
        assert np.all(np.abs(np.array(r["qd"])) <= np.array(v) + 1e-12)
        assert np.all(np.abs(np.array(r["qdd"])) <= np.array(a) + 1e-12)
    assert res[-1]["limits_active"]
    assert res[-1]["duration"] < 1.06 * t_opt


def test_minimum_jerk_dominates_ruckig(binary, straight):
    """For each jerk-limited ruckig move (a feasible C² trajectory), the
    optimiser has a point at least as fast with no more jerk integral: at
    λ = 5C/T_r⁶ it returns the duration T_r itself when no limit is active;
    when one is, a somewhat larger λ brings T_f below T_r."""
    c = 720.0 * float(np.sum(ct.GOAL**2))
    for jerk in ct.RUCKIG_JERKS:
        rk = ct.run_ruckig(straight[0], straight[-1], ct.PAPER_VELOCITY, ct.PAPER_ACCELERATION, jerk)
        lam_r = 5 * c / rk["duration"] ** 6
        lambdas = [lam_r * f for f in (1.0, 1.5, 2.0, 4.0, 10.0, 100.0)]
        res = ct.run_optimiser(binary, straight, ct.PAPER_VELOCITY, ct.PAPER_ACCELERATION, lambdas, samples=10)
        assert any(
            r["duration"] <= rk["duration"] * (1 + 1e-6) and r["jerk_integral"] <= rk["jerk_integral"] for r in res
        ), (jerk, rk, [(r["duration"], r["jerk_integral"]) for r in res])


def test_bad_request_is_an_error(binary, straight):
    with pytest.raises(RuntimeError):
        ct.run_optimiser(binary, straight, ct.PAPER_VELOCITY, [-1.0] * 7, [1.0])
