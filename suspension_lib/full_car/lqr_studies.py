"""The LQR penalty studies of the full car (thesis sec. 4.2) and the minimum-power curves it left open.

The penalised outputs are ``y_p = [ad, zsav, ztav] = C_p x + D_p u`` with weights ``W = diag(p1, p2, p3)``
and the control penalty ``p4`` on every actuator (eqs. 4.9-4.10):

    Q = C_p' W C_p,   R = D_p' W D_p + p4 I,   S = C_p' W D_p.

The LQR gain does not change when all four penalties are multiplied by the same factor (the cost is only
scaled), so the design space has three dimensions, not the four of the thesis' "n^4 ways".
"""

from __future__ import annotations

import itertools
import warnings
from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np
import scipy.optimize

from ..validation import finite_array, positive_array
from .model import OUTPUT_NAMES, FullCar
from .random_response import cg_acceleration_rms, rms_response
from ..design.lqr import LQRDesign, RiccatiError, output_weighted_lqr
from ..lti.schur import real_schur
from ..lti.system import UnstableSystemError

__all__ = ["PENALIZED_OUTPUTS", "penalized_lqr", "PenaltyResult", "evaluate", "penalty_sweep",
           "MinimumPowerPoint", "minimum_power_curve", "lowest_reachable_percent", "DEFAULT_LOG10_BOUNDS",
           "power_at_level"]

PENALIZED_OUTPUTS = ("ad", "zsav", "ztav")


def _penalties(penalties) -> np.ndarray:
    return positive_array("penalties", penalties, (4,), what="(p1, p2, p3, p4)")


def _require_full_car(car) -> None:
    if not isinstance(car, FullCar):
        from ..validation import InputTypeError
        raise InputTypeError(f"car must be a FullCar (FullCar.thesis() or FullCar.physical()), "
                             f"got {type(car).__name__}")


def _passive_rms(passive) -> dict:
    if not isinstance(passive, dict) or any(name not in passive for name in OUTPUT_NAMES):
        from ..validation import InputTypeError
        raise InputTypeError(f"passive must be a dict with the rms of the {len(OUTPUT_NAMES)} outputs "
                             f"{OUTPUT_NAMES} (as rms_response returns), got {type(passive).__name__}")
    return passive


def penalized_lqr(car: FullCar, penalties) -> LQRDesign:
    """The thesis' full-car LQR for ``penalties = (p1, p2, p3, p4)`` (all > 0).

    Parameters
    ----------
    car : FullCar
        Either variant.
    penalties : array_like, shape (4,)
        ``(p1, p2, p3, p4)``: weights on ad, zsav, ztav and the actuator forces, all > 0.

    Returns
    -------
    LQRDesign
        Its ``gain`` has shape (4, 14), ``u = -G x``.
    """
    _require_full_car(car)
    p = _penalties(penalties)
    idx = [OUTPUT_NAMES.index(n) for n in PENALIZED_OUTPUTS]
    plant = SimpleNamespace(A=car.A, B=car.B, L=car.L, C=car.C[idx], D=car.D[idx], F=car.F[idx],
                            output_names=PENALIZED_OUTPUTS, state_names=car.state_names)
    return output_weighted_lqr(plant, p[3], p[:3])


@dataclass(frozen=True)
class PenaltyResult:
    """One LQR design evaluated on the random road.

    Attributes
    ----------
    penalties : numpy.ndarray, shape (4,)
    gain : numpy.ndarray, shape (4, 14)
    rms : dict
        :func:`suspension_lib.rms_response` of the closed loop.
    percent : dict
        Each of the 11 outputs in percent of the passive car's rms, plus ``"cg"`` (c.g. acceleration).
    power_hp : float
    """

    penalties: np.ndarray
    gain: np.ndarray
    rms: dict
    percent: dict
    power_hp: float


def evaluate(car: FullCar, penalties, *, passive: dict | None = None, speed_kmh: float = 80.0,
             with_cg: bool = False) -> PenaltyResult:
    """Design the LQR for ``penalties`` and evaluate its rms response and power.

    Parameters
    ----------
    car : FullCar
    penalties : array_like, shape (4,)
        ``(p1, p2, p3, p4)``, all > 0.
    passive : dict, optional
        The passive car's rms (with ``"cg"``), to save recomputing it.
    speed_kmh : float
        Forward speed (km/h).
    with_cg : bool
        Also the c.g. acceleration in percent of passive (``percent["cg"]``).

    Returns
    -------
    PenaltyResult
    """
    design = penalized_lqr(car, penalties)
    passive = _passive(car, speed_kmh) if passive is None else _passive_rms(passive)
    r = rms_response(car, design.gain, speed_kmh)
    percent = {name: 100.0 * r[name] / passive[name] for name in OUTPUT_NAMES}
    if with_cg:
        cg_passive = passive["cg"] if "cg" in passive else cg_acceleration_rms(car, None, speed_kmh)
        percent["cg"] = 100.0 * cg_acceleration_rms(car, design.gain, speed_kmh) / cg_passive
    return PenaltyResult(np.asarray(penalties, float), design.gain, r, percent, r["power_hp"])


_PASSIVE_CACHE: dict = {}


def _passive(car: FullCar, speed_kmh: float) -> dict:
    # the passive rms of a car at a speed, computed once (keyed by the car object, which is kept alive)
    key = (id(car), float(speed_kmh))
    hit = _PASSIVE_CACHE.get(key)
    if hit is not None and hit[0] is car:
        return dict(hit[1])
    passive = dict(rms_response(car, None, speed_kmh))
    passive["cg"] = cg_acceleration_rms(car, None, speed_kmh)
    if len(_PASSIVE_CACHE) > 64:
        _PASSIVE_CACHE.clear()
    _PASSIVE_CACHE[key] = (car, passive)
    return dict(passive)


def penalty_sweep(car: FullCar, penalties, index: int, values, *, speed_kmh: float = 80.0, with_cg: bool = False,
                  progress=None) -> list[PenaltyResult]:
    """Vary penalty ``index`` (0 for p1 ... 3 for p4) over ``values``, the others fixed (figs. 4.12, 4.15)."""
    base = _penalties(penalties)
    if index not in (0, 1, 2, 3):
        raise ValueError(f"index must be 0, 1, 2 or 3 (p1..p4), got {index!r}")
    passive = _passive(car, speed_kmh)
    results = []
    values = list(values)
    for i, value in enumerate(values):
        p = base.copy()
        p[index] = value
        results.append(evaluate(car, p, passive=passive, speed_kmh=speed_kmh, with_cg=with_cg))
        if progress is not None:
            progress(i + 1, len(values))
    return results


# A design whose Riccati equation has no stabilising solution: infeasible, with a huge power and outputs.
_INFEASIBLE = SimpleNamespace(power_hp=1e6, percent={n: 1e6 for n in OUTPUT_NAMES + ("cg",)})

#: Default search box of the global minimum-power search: log10 of p1, p2, p3 with p4 = 1e-3. Below the lower
#: bound a weighted output costs less than 1e-6 of the control term for any rms the car produces (the design is
#: passive along that axis); above the upper bound the weight dominates the control cost by more than 1e6, the
#: regime where the LQR has converged to its cheap-control limit (the curves of figs. 4.12 and 4.15 are flat
#: there) and the Riccati equation becomes too ill-conditioned to solve.
DEFAULT_LOG10_BOUNDS = (-6.0, 10.0)

#: Local refinements of the first (easiest) level of a curve, from that many of the cheapest feasible grid
#: designs: the landscape of the power over the penalties has several basins (the tire-deflection target above all).
FIRST_LEVEL_STARTS = 8


@dataclass(frozen=True)
class MinimumPowerPoint:
    """The least power found for one improvement level of one output.

    Attributes
    ----------
    target : str
    level_percent : float
        The level asked for (percent of passive).
    result : PenaltyResult or None
        The least-power design found (evaluated by :func:`evaluate`), or None: no design in the search box
        reaches the level with the other two penalised outputs at or below passive.
    evaluations : int
        Designs evaluated by the whole search (all levels).
    lowest_reached_percent : float
        The lowest ``target`` percentage among all the feasible designs the search evaluated (the other two
        at or below passive): when ``result`` is None, the level is unreachable and this is how far it got.
    """

    target: str
    level_percent: float
    result: PenaltyResult | None
    evaluations: int
    lowest_reached_percent: float = float("nan")

    @property
    def reached(self) -> bool:
        """True when a design reaching the level was found."""
        return self.result is not None


def _fast_gain(car: FullCar, p: np.ndarray, check_stability: bool = True) -> np.ndarray:
    """The LQR gain of :func:`penalized_lqr` by an ordered Schur form of the Hamiltonian (several times faster
    than the QZ route); its Riccati residual and loop stability are checked, and on any doubt the public route
    is used instead (which raises :class:`RiccatiError` when there is no solution)."""
    parts = _hamiltonian_parts(car)
    A, B, n = car.A, car.B, car.A.shape[0]
    # Q = sum p_i c_i c_i', R = sum p_i d_i d_i' + p4 I, S = sum p_i c_i d_i' (the three penalised outputs)
    w = p[:3]
    Q = np.tensordot(w, parts.cc, axes=1)
    R = np.tensordot(w, parts.dd, axes=1) + p[3] * np.eye(4)
    S = np.tensordot(w, parts.cd, axes=1)
    try:
        # the gain is invariant to a common scaling of Q, R, S: bring them to comparable norms
        c = 1.0 / np.sqrt(_fro(R) * max(_fro(Q), 1e-300))
        Q, R, S = Q * c, R * c, S * c
        Ri = np.linalg.inv(R)
        BRi = B @ Ri
        H = np.empty((2 * n, 2 * n))
        H[:n, :n] = A - BRi @ S.T
        H[:n, n:] = -BRi @ B.T
        H[n:, :n] = S @ Ri @ S.T - Q
        H[n:, n:] = -H[:n, :n].T
        for balanced in (False, True):
            if balanced:
                # symplectic diagonal balancing diag(s, 1/s) (keeps the Hamiltonian structure)
                _, (scaling, _) = scipy.linalg.matrix_balance(H, permute=False, separate=True)
                e = np.log2(scaling)
                d = 2.0 ** np.round((e[:n] - e[n:]) / 2)
                Ds = np.concatenate([d, 1.0 / d])
                _, U, sdim = real_schur(H / Ds[:, None] * Ds[None, :], stable_first=True)
                U = Ds[:, None] * U
            else:
                _, U, sdim = real_schur(H, stable_first=True)
            if sdim != n:
                continue
            K = np.linalg.solve(U[:n, :n].T, U[n:, :n].T).T
            K = 0.5 * (K + K.T)
            KBS = K @ B + S
            G = Ri @ KBS.T
            KA = K @ A
            residual = KA + KA.T + Q - KBS @ G
            scale = _fro(KA) + _fro(Q) + _fro(KBS @ G)
            if _fro(residual) <= 1e-8 * scale and (
                    not check_stability or np.max(np.linalg.eigvals(A - B @ G).real) < 0):
                return G  # (without the check, rms_response's own stability check refuses an unstable loop)
    except (np.linalg.LinAlgError, ValueError):
        pass
    return penalized_lqr(car, p).gain


def _fro(M: np.ndarray) -> float:
    return float(np.sqrt(np.vdot(M, M)))


@dataclass(frozen=True)
class _HamiltonianParts:
    cc: np.ndarray   # (3, 14, 14) c_i c_i' of the penalised output rows
    dd: np.ndarray   # (3, 4, 4)   d_i d_i'
    cd: np.ndarray   # (3, 14, 4)  c_i d_i'


_PARTS: dict = {}


def _hamiltonian_parts(car: FullCar) -> _HamiltonianParts:
    entry = _PARTS.get(id(car))
    if entry is None or entry[0] is not car:
        idx = [OUTPUT_NAMES.index(n) for n in PENALIZED_OUTPUTS]
        Cp, Dp = np.asarray(car.C)[idx], np.asarray(car.D)[idx]
        parts = _HamiltonianParts(np.einsum("ki,kj->kij", Cp, Cp), np.einsum("ki,kj->kij", Dp, Dp),
                                  np.einsum("ki,kj->kij", Cp, Dp))
        if len(_PARTS) >= 16:
            _PARTS.clear()
        entry = _PARTS[id(car)] = (car, parts)
    return entry[1]


def _levels(levels_percent) -> np.ndarray:
    from ..validation import InputTypeError

    if isinstance(levels_percent, (str, bytes)) or np.isscalar(levels_percent):
        raise InputTypeError(f"levels_percent must be a sequence of levels (percent of passive), got {levels_percent!r}")
    raw = np.asarray(list(levels_percent), dtype=object)
    if raw.size == 0:
        raise ValueError("levels_percent must list at least one level")
    levels = finite_array("levels_percent", list(levels_percent), (None,))
    if np.any(levels <= 0):
        raise ValueError(f"levels_percent must all be > 0 (percent of passive), got {levels.tolist()}")
    return levels


def minimum_power_curve(car: FullCar, target: str, levels_percent, *, seeds=(), p4: float = 1e-3,
                        speed_kmh: float = 80.0, global_search: bool = True,
                        bounds_log10=DEFAULT_LOG10_BOUNDS, grid_points: int = 8, progress=None) -> list[MinimumPowerPoint]:
    """For each level, the least actuator power whose LQR brings ``target`` to ``level`` percent of passive
    without raising the other two penalised outputs above passive.

    The design space is ``log10(p1, p2, p3)`` with ``p4`` fixed (the LQR is invariant to a common scaling of
    the four penalties). The search is global: a coarse grid of ``grid_points`` per axis over
    ``bounds_log10`` (shared by every level), then, for each level, a local constrained refinement (SLSQP on
    log10 of the power) from the cheapest feasible grid point and from the previous level's optimum. Every
    design evaluated on the way is a candidate for every level, so the curve is monotone in the level and never
    above a seed. A design whose Riccati equation has no stabilising solution counts as infeasible. A level no
    design reaches is returned with ``result=None`` and the lowest level reached.

    Parameters
    ----------
    car : FullCar
    target : {"ad", "zsav", "ztav"}
    levels_percent : sequence of float
        Improvement levels, percent of the passive rms, each finite and > 0 (any order).
    seeds : sequence of array_like, shape (4,)
        Extra starting designs (rescaled to ``p4``), e.g. the thesis' one-parameter sweeps.
    p4 : float
        The control penalty (> 0) that fixes the scale.
    speed_kmh : float
        Forward speed (km/h).
    global_search : bool
        False skips the grid: only the seeds and the local refinement (the former, seeded behaviour).
    bounds_log10 : (float, float)
        Search box of each ``log10(p_i)`` (with ``p4`` = 1e-3 it is relative to that scale), see
        :data:`DEFAULT_LOG10_BOUNDS`.
    grid_points : int
        Grid points per axis (>= 2): ``grid_points**3`` designs.

    Returns
    -------
    list of MinimumPowerPoint
        One per level, in the order given.

    Examples
    --------
    >>> from suspension_lib import FullCar
    >>> curve = minimum_power_curve(FullCar.thesis(), "ad", [60.0])  # doctest: +SKIP
    >>> round(curve[0].result.power_hp, 3)                            # doctest: +SKIP
    0.10
    """
    from ..validation import positive_finite, positive_integer, require_boolean

    if not isinstance(car, FullCar):
        from ..validation import InputTypeError
        raise InputTypeError(f"car must be a FullCar, got {type(car).__name__}")
    if target not in PENALIZED_OUTPUTS:
        raise ValueError(f"target must be one of {PENALIZED_OUTPUTS}, got {target!r}")
    levels = _levels(levels_percent)
    p4 = positive_finite("p4", p4)
    require_boolean("global_search", global_search)
    grid_points = positive_integer("grid_points", grid_points)
    if grid_points < 2:
        raise ValueError(f"grid_points must be >= 2, got {grid_points}")
    lo, hi = (float(b) for b in finite_array("bounds_log10", bounds_log10, (2,)))
    if not lo < hi:
        raise ValueError(f"bounds_log10 must be (low, high) with low < high, got {(lo, hi)}")
    seed_list = [_penalties(s) for s in seeds]
    others = [n for n in PENALIZED_OUTPUTS if n != target]
    passive = _passive(car, speed_kmh)
    keys = PENALIZED_OUTPUTS
    # rounded z -> (power_hp, {output: percent}) or None (infeasible). The evaluations are shared with the
    # other searches on the same car, speed and p4 (one grid serves every output and level); ``cache`` holds
    # only those this search asked for, so its answer does not depend on what was searched before.
    shared = _shared_evaluations(car, speed_kmh, p4)
    cache: dict = {}

    def at(z):
        z = np.clip(np.asarray(z, float), lo - 2.0, hi + 2.0)
        key = tuple(np.round(z, 9))
        if key not in cache:
            if key not in shared:
                p = np.concatenate([10.0 ** z, [p4]])
                try:
                    r = rms_response(car, _fast_gain(car, p, check_stability=False), speed_kmh)
                    shared[key] = (r["power_hp"], {k: 100.0 * r[k] / passive[k] for k in keys})
                except (RiccatiError, UnstableSystemError):
                    shared[key] = None
            cache[key] = shared[key]
        return cache[key]

    def violation(z, level):
        v = at(z)
        if v is None:
            return np.inf
        return max(v[1][target] - level, *(v[1][o] - 100.0 for o in others), 0.0)

    def feasible(v, level, slack=1e-6):
        return v is not None and v[1][target] <= level + slack and all(v[1][o] <= 100.0 + slack for o in others)

    starts = [np.log10(s[:3] * p4 / s[3]) for s in seed_list]
    for z in starts:
        at(z)
    if global_search:
        axis = np.linspace(lo, hi, grid_points)
        for z in itertools.product(axis, axis, axis):
            at(z)

    if not cache:  # no seeds and no grid: the former default start, all penalties equal to p4
        at(np.full(3, np.log10(p4)))

    def objective(z):
        v = at(z)
        return 6.0 if v is None else float(np.log10(max(v[0], 1e-12)))

    def others_ok(z):
        return [100.0 - _percent(at(z), o) for o in others]

    def refine(z0, fun, constraints):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            return scipy.optimize.minimize(fun, z0, method="SLSQP", constraints=constraints, bounds=[(lo, hi)] * 3,
                                           options={"maxiter": 25, "ftol": 1e-6, "eps": 1e-4}).x

    def solve(level, z0):
        constraints = [{"type": "ineq", "fun": lambda z: [level - _percent(at(z), target)] + others_ok(z)}]
        x = refine(z0, objective, constraints)
        return x if feasible(at(x), level, 1e-3) else None

    def cheapest(level, count=1):
        candidates = sorted(((v[0], z) for z, v in cache.items() if feasible(v, level, 1e-3)), key=lambda c: c[0])
        if count == 1:
            return np.array(candidates[0][1]) if candidates else None
        return [np.array(z) for _, z in candidates[:count]]

    order = sorted({float(L) for L in levels}, reverse=True)  # easiest first
    optimum: dict = {}
    # 1. forward pass, easiest level first, from the previous level's optimum (a continuation along the curve)
    #    and from the cheapest feasible design evaluated so far (grid, seeds, earlier optima); with neither,
    #    from the design closest to feasibility. An unreachable level drives the search towards the floor.
    previous = None
    for count, level in enumerate(order):
        pool = [] if previous is None else [previous]
        # the first level starts from the FIRST_LEVEL_STARTS cheapest feasible designs (several basins), the
        # others from the cheapest one besides the continuation
        for z1 in cheapest(level, FIRST_LEVEL_STARTS) if previous is None else [cheapest(level)]:
            if z1 is not None and not any(np.allclose(z1, q) for q in pool):
                pool.append(z1)
        if not pool:
            pool = [min((np.array(z) for z in cache), key=lambda z: violation(z, level))]
        for z0 in pool:
            x = solve(level, z0)
            if x is not None and (level not in optimum or at(x)[0] < at(optimum[level])[0]):
                optimum[level] = x
        previous = optimum.get(level, previous)
        if progress is not None:
            progress(count + 1, 2 * len(order))
    # 2. backward pass, hardest level first: the next harder level's optimum is feasible here, so the local
    #    search starts inside the feasible set
    harder = None
    for count, level in enumerate(reversed(order)):
        if harder is not None and not (level in optimum and np.allclose(harder, optimum[level])):
            x = solve(level, harder)
            if x is not None and (level not in optimum or at(x)[0] < at(optimum[level])[0]):
                optimum[level] = x
        harder = optimum.get(level, harder)
        if progress is not None:
            progress(len(order) + count + 1, 2 * len(order))
    evaluations = len(cache)
    feasible_points = [(z, v) for z, v in cache.items() if v is not None and all(v[1][o] <= 100.0 + 1e-3 for o in others)]
    lowest = min((v[1][target] for _, v in feasible_points), default=float("nan"))
    curve = []
    final: dict = {}
    for level in levels:
        ok = [(v[0], z) for z, v in feasible_points if v[1][target] <= level + 1e-3]
        result = None
        if ok:
            z = min(ok)[1]
            if z not in final:
                final[z] = evaluate(car, np.concatenate([10.0 ** np.asarray(z), [p4]]), passive=passive,
                                    speed_kmh=speed_kmh)
            result = final[z]
        curve.append(MinimumPowerPoint(target, float(level), result, evaluations, float(lowest)))
    return curve


_SHARED: dict = {}


def _shared_evaluations(car: FullCar, speed_kmh: float, p4: float) -> dict:
    """The design evaluations of :func:`minimum_power_curve` for one car, speed and ``p4`` (the last few kept)."""
    key = (id(car), float(speed_kmh), float(p4))
    entry = _SHARED.get(key)
    if entry is None or entry[0] is not car:
        if len(_SHARED) >= 6:
            _SHARED.pop(next(iter(_SHARED)))
        entry = _SHARED[key] = (car, {})
    return entry[1]


def _percent(v, output):
    return 1e6 if v is None else v[1][output]


def lowest_reachable_percent(car: FullCar, target: str, *, speed_kmh: float = 80.0, p4: float = 1e-3,
                             bounds_log10=DEFAULT_LOG10_BOUNDS, grid_points: int = 8) -> MinimumPowerPoint:
    """The lowest level of ``target`` any LQR of the penalty space reaches with the other two penalised
    outputs at or below passive (a global search for a level of 0 %, which is never reachable).

    Returns
    -------
    MinimumPowerPoint
        ``lowest_reached_percent`` is the answer; ``result`` is None.
    """
    # minimise the target itself: a level far below what is reachable drives the local refinement
    # towards the floor from the best grid points
    return minimum_power_curve(car, target, [1e-3], p4=p4, speed_kmh=speed_kmh, bounds_log10=bounds_log10,
                               grid_points=grid_points)[0]


def power_at_level(results, target: str, level_percent: float, *, others_at_most_passive: bool = True):
    """The power at which a one-parameter sweep first brings ``target`` down to ``level_percent``.

    Linear interpolation of the power against the target's percentage on the sweep's improving branch (from
    its first design up to the one with the lowest ``target``), keeping only designs whose other two penalised
    outputs are at or below passive when ``others_at_most_passive``.

    Parameters
    ----------
    results : sequence of PenaltyResult
        A sweep (:func:`penalty_sweep`), in sweep order.
    target : {"ad", "zsav", "ztav"}
    level_percent : float
        Percent of passive (finite).
    others_at_most_passive : bool
        Drop designs that raise another penalised output above passive.

    Returns
    -------
    float or None
        Power (hp), or None when the sweep never reaches the level.
    """
    from ..validation import finite_real

    if target not in PENALIZED_OUTPUTS:
        raise ValueError(f"target must be one of {PENALIZED_OUTPUTS}, got {target!r}")
    level = finite_real("level_percent", level_percent)
    results = list(results)
    if not all(isinstance(r, PenaltyResult) for r in results):
        raise TypeError("results must be PenaltyResult objects (from penalty_sweep or evaluate)")
    others = [o for o in PENALIZED_OUTPUTS if o != target]
    ok = [r for r in results if not others_at_most_passive or all(r.percent[o] <= 100.0 for o in others)]
    if not ok:
        return None
    values = np.array([r.percent[target] for r in ok])
    if values.min() > level:
        return None
    stop = int(np.argmin(values)) + 1
    values, power = values[:stop], np.array([r.power_hp for r in ok[:stop]])
    order = np.argsort(values)
    return float(np.interp(level, values[order], power[order]))
