"""The full-car LQR penalty studies and the minimum-power search."""

import numpy as np
import pytest

from suspension_lib import FullCar
from suspension_lib.full_car.lqr_studies import evaluate, minimum_power_curve, penalized_lqr, penalty_sweep

CAR = FullCar.thesis()


def test_fig_4_16_gain_matrix():
    # the thesis prints its gains under the opposite sign of u (u > 0 pulls body and wheel together)
    G = -penalized_lqr(CAR, [5e-4, 5e7, 1.6e5, 0.01]).gain / 1e4
    np.testing.assert_allclose(G[0, [0, 1, 3, 4, 7, 8, 10, 11]],
                               [-0.734, 0.206, -0.513, -0.494, -0.248, -0.028, 0.010, 0.003], atol=6e-4)
    np.testing.assert_allclose(G[2, [0, 1, 3, 4, 7, 8, 10, 11]],
                               [-1.760, 0.115, -0.600, -0.805, -0.329, -0.079, 0.014, 0.005], atol=6e-4)


def test_lqr_is_invariant_to_a_common_scaling_of_the_penalties():
    p = np.array([140.0, 400.0, 4e4, 1e-3])
    np.testing.assert_allclose(penalized_lqr(CAR, p).gain, penalized_lqr(CAR, 37.0 * p).gain, rtol=1e-6, atol=1e-6)


def test_fig_4_14_outputs():
    r = evaluate(CAR, [140.0, 400.0, 4e4, 1e-3], with_cg=True)
    assert r.percent["ad"] == pytest.approx(46.3, abs=0.1)
    assert r.power_hp == pytest.approx(0.1218, abs=5e-4)
    assert 0 < r.percent["cg"] < 100


@pytest.mark.parametrize("bad", [[0.0, 1.0, 1.0, 1.0], [1.0, -1.0, 1.0, 1.0], [1.0, 1.0, 1.0], [np.nan, 1, 1, 1]])
def test_penalties_validated(bad):
    with pytest.raises(ValueError, match="penalties"):
        penalized_lqr(CAR, bad)


def test_sweep_index_validated():
    with pytest.raises(ValueError, match="index"):
        penalty_sweep(CAR, [1.0, 1.0, 1.0, 1.0], 4, [1.0])


def test_minimum_power_is_never_above_its_seeds():
    sweep = penalty_sweep(CAR, [2.0, 400.0, 4e4, 1e-3], 0, np.geomspace(10.0, 1e4, 9))
    levels = [70.0, 50.0]
    # a 3-point grid (27 designs) instead of the default 8 (512): the seeds still join a global search, and
    # the curve is the same as with the default grid (0.0697 / 0.1121 hp, below the seeds' 0.0776 / 0.1195)
    curve = minimum_power_curve(CAR, "ad", levels, seeds=[r.penalties for r in sweep], grid_points=3)
    for point in curve:
        assert point.result is not None
        assert point.result.percent["ad"] <= point.level_percent + 1e-3
        assert point.result.percent["zsav"] <= 100 + 1e-3 and point.result.percent["ztav"] <= 100 + 1e-3
        seed_power = [r.power_hp for r in sweep if r.percent["ad"] <= point.level_percent
                      and r.percent["zsav"] <= 100 and r.percent["ztav"] <= 100]
        assert point.result.power_hp <= min(seed_power) + 1e-12
    assert curve[0].result.power_hp < curve[1].result.power_hp


def test_minimum_power_rejects_unknown_target():
    with pytest.raises(ValueError, match="target"):
        minimum_power_curve(CAR, "zs1", [90.0])


# --------------------------------------------------------------------------- the global minimum-power search
import scipy.optimize  # noqa: E402

from suspension_lib import UnstableSystemError, rms_response  # noqa: E402
from suspension_lib.design.lqr import RiccatiError  # noqa: E402
from suspension_lib.full_car import lqr_studies  # noqa: E402
from suspension_lib.full_car.lqr_studies import (DEFAULT_LOG10_BOUNDS, PenaltyResult,  # noqa: E402
                                                 lowest_reachable_percent, power_at_level)


def _de_minimum(target, level, seed=3):
    """An independent global search: differential evolution on power + a steep penalty on violations.

    Its cost designs each LQR with ``_fast_gain`` (the Schur route the library's search uses, ~13x faster than
    the public QZ route of ``penalized_lqr``; test_fast_gain_equals_the_public_lqr checks they agree, and so
    does the end of this function at DE's optimum) so that the ~250-600 evaluations take ~1-3 s instead of
    ~24 s. DE's population stage visits the same designs either way (same seed, same costs to ~1e-12); its
    finite-difference polish is *better* on the fast route (zsav 70 %: 0.0671 hp, the public route stalled at
    0.0760 hp), so the comparison below is at least as strict as before."""
    passive = rms_response(CAR)
    others = [o for o in ("ad", "zsav", "ztav") if o != target]

    def penalised(power, percent):
        excess = max(percent[target] - level, 0.0) + sum(max(percent[o] - 100.0, 0.0) for o in others)
        return power + 10.0 * excess

    def cost(z):
        try:
            r = rms_response(CAR, lqr_studies._fast_gain(CAR, np.concatenate([10.0 ** z, [1e-3]])))
        except (RiccatiError, UnstableSystemError):
            return 1e3
        return penalised(r["power_hp"], {o: 100.0 * r[o] / passive[o] for o in ("ad", "zsav", "ztav")})

    lo, hi = DEFAULT_LOG10_BOUNDS
    res = scipy.optimize.differential_evolution(cost, [(lo, hi)] * 3, seed=seed, maxiter=8, popsize=6,
                                                tol=1e-10, polish=True)
    # the reference value on the public route (penalized_lqr + rms_response) at DE's optimum
    public = evaluate(CAR, np.concatenate([10.0 ** res.x, [1e-3]]), passive=dict(passive, cg=1.0))
    theirs = penalised(public.power_hp, public.percent)
    assert theirs == pytest.approx(res.fun, rel=1e-6)
    return theirs


@pytest.fixture(scope="module")
def global_curves():
    # 5 grid points per axis (125 designs, was 6: 216): ad 60 % at 0.0932 hp, zsav 70 % at 0.0671 hp, both
    # within 2 % of differential evolution (0.0939 / 0.0671); with 4 points ad ends at 0.110 hp and the DE
    # comparison fails, so it still discriminates
    return {"ad": minimum_power_curve(CAR, "ad", [60.0], grid_points=5),
            "zsav": minimum_power_curve(CAR, "zsav", [70.0, 40.0], grid_points=5)}


def test_global_search_finds_the_minimum_without_seeds(global_curves):
    point = global_curves["ad"][0]
    # the former seedless default returned 0.216 hp here
    assert point.result is not None and point.result.power_hp < 0.12
    assert point.result.percent["ad"] <= 60.0 + 1e-3
    assert point.result.percent["zsav"] <= 100 + 1e-3 and point.result.percent["ztav"] <= 100 + 1e-3


@pytest.mark.parametrize("target, level, index", [("ad", 60.0, 0), ("zsav", 70.0, 0)])
def test_global_search_agrees_with_differential_evolution(global_curves, target, level, index):
    ours = global_curves[target][index].result.power_hp
    theirs = _de_minimum(target, level)
    # DE's penalised optimum may sit a hair inside the violation; ours must not be more than 2 % above it
    assert ours <= theirs * 1.02 + 1e-6


def test_unreachable_level_is_reported_not_raised(global_curves):
    reachable, unreachable = global_curves["zsav"]
    assert reachable.reached and not unreachable.reached and unreachable.result is None
    # the lowest level reached is stated, and is above the level asked and below the reachable one
    assert 40.0 < unreachable.lowest_reached_percent <= reachable.result.percent["zsav"]


def test_riccati_failures_inside_the_optimiser_count_as_infeasible(monkeypatch):
    def failing(car, p, check_stability=True):
        raise RiccatiError("no stabilising solution (test)")

    monkeypatch.setattr(lqr_studies, "_fast_gain", failing)
    curve = minimum_power_curve(CAR, "ad", [60.0], global_search=False, seeds=[[140.0, 400.0, 4e4, 1e-3]])
    assert curve[0].result is None and np.isnan(curve[0].lowest_reached_percent)


@pytest.mark.parametrize("levels, match", [([np.nan], "levels_percent"), ([np.inf], "levels_percent"),
                                           ([-5.0], "levels_percent"), ([0.0], "levels_percent"),
                                           ([], "levels_percent"), (60.0, "levels_percent"),
                                           ("60", "levels_percent"), ([60.0, "50"], "levels_percent"),
                                           ([60.0 + 1j], "levels_percent")])
def test_minimum_power_levels_are_validated(levels, match):
    with pytest.raises((TypeError, ValueError), match=match):
        minimum_power_curve(CAR, "ad", levels)


@pytest.mark.parametrize("kwargs, match", [({"p4": -1.0}, "p4"), ({"p4": np.nan}, "p4"),
                                           ({"grid_points": 1}, "grid_points"), ({"grid_points": 2.5}, "grid_points"),
                                           ({"bounds_log10": (4.0, -4.0)}, "bounds_log10"),
                                           ({"bounds_log10": (0.0, np.inf)}, "bounds_log10"),
                                           ({"global_search": "yes"}, "global_search")])
def test_minimum_power_options_are_validated(kwargs, match):
    with pytest.raises((TypeError, ValueError), match=match):
        minimum_power_curve(CAR, "ad", [60.0], **kwargs)


def test_minimum_power_refuses_a_non_car():
    with pytest.raises(TypeError, match="car must be a FullCar"):
        minimum_power_curve("thesis", "ad", [60.0])


def test_fast_gain_equals_the_public_lqr():
    for p in ([140.0, 400.0, 4e4, 1e-3], [5e-4, 5e7, 1.6e5, 0.01], [1e-6, 1e10, 1e-6, 1e-3]):
        G = penalized_lqr(CAR, p).gain
        np.testing.assert_allclose(lqr_studies._fast_gain(CAR, np.array(p)), G, rtol=0, atol=1e-6 * np.abs(G).max())


def test_lowest_reachable_percent_is_a_floor():
    floor = lowest_reachable_percent(CAR, "ztav", grid_points=5)
    assert floor.result is None and 85.0 < floor.lowest_reached_percent < 100.0


def test_power_at_level_interpolates_on_the_improving_branch():
    sweep = penalty_sweep(CAR, [2.0, 400.0, 4e4, 1e-3], 0, np.geomspace(2.0, 5e6, 9))
    ad = [r.percent["ad"] for r in sweep]
    level = 0.5 * (ad[2] + ad[3])
    power = power_at_level(sweep, "ad", level)
    assert sweep[2].power_hp < power < sweep[3].power_hp
    assert power_at_level(sweep, "ad", ad[0] - 1e-9 + 0.0) is not None
    assert power_at_level(sweep, "ad", -1.0) is None  # never reached


@pytest.mark.parametrize("args, error", [(("x", 50.0), ValueError), (("ad", np.nan), ValueError),
                                         (("ad", "50"), TypeError)])
def test_power_at_level_validates(args, error):
    sweep = penalty_sweep(CAR, [2.0, 400.0, 4e4, 1e-3], 0, [10.0])
    with pytest.raises(error):
        power_at_level(sweep, *args)
    with pytest.raises(TypeError, match="PenaltyResult"):
        power_at_level([{"ad": 1.0}], "ad", 50.0)
    assert isinstance(sweep[0], PenaltyResult)


def test_quarter_car_and_bad_passive_refused_by_name():
    from suspension_lib import QuarterCar, rms_response

    with pytest.raises(TypeError, match="car must be a FullCar"):
        penalized_lqr(QuarterCar(), [1.0, 2.0, 3.0, 1e-3])
    with pytest.raises(TypeError, match="car must be a FullCar"):
        evaluate(QuarterCar(), [140.0, 400.0, 4e4, 1e-3])
    with pytest.raises(TypeError, match="passive must be a dict"):
        evaluate(CAR, [140.0, 400.0, 4e4, 1e-3], passive="x")
    passive = {k: v for k, v in rms_response(CAR).items() if k != "cg"}
    with_cg = evaluate(CAR, [140.0, 400.0, 4e4, 1e-3], passive=passive, with_cg=True)
    assert with_cg.percent["cg"] == pytest.approx(evaluate(CAR, [140.0, 400.0, 4e4, 1e-3], with_cg=True).percent["cg"])


def test_shared_evaluations_do_not_change_the_answer():
    """Searches on the same car share their design evaluations (speed), but each answer depends only on
    the designs it asked for: a search after other searches equals the same search run first."""
    from suspension_lib.full_car import FullCar
    from suspension_lib.full_car import lqr_studies as ls

    car = FullCar.thesis()
    ls._SHARED.clear()
    # the 3-point grid is a subset of the 5-point one, so the second search evaluates every grid design of
    # the first and ~100 more around them: any of those leaking into the repeated search would change it
    first = ls.minimum_power_curve(car, "zsav", [80.0], grid_points=3)[0]
    ls.minimum_power_curve(car, "ad", [60.0], grid_points=5)   # fills the shared evaluations further
    again = ls.minimum_power_curve(car, "zsav", [80.0], grid_points=3)[0]
    assert again.result.power_hp == first.result.power_hp
    assert again.evaluations == first.evaluations
    assert again.lowest_reached_percent == first.lowest_reached_percent
