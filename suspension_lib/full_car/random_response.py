"""Rms response of the full car to Rill's random road, with the front-rear delay (thesis secs. 3.2-3.3).

The vehicle (closed loop ``x' = (A - B G) x + L zr``) is augmented with the road filters
(``xi' = Ar xi + Gr w``, ``zr = XF xi``) into an 18-state system driven by four white noises
``w = [w1, w2, w3, w4]`` of intensity ``q0``, where the rear noises are the front ones delayed:
``w3(t) = w1(t - d)``, ``w4(t) = w2(t - d)``, ``d = (a + b) / v``. Its steady covariance solves (eq. 3.29)

    A0 P + P A0' + q0 [L0 L0' + Phi (L1 L3' + L2 L4') + (L3 L1' + L4 L2') Phi'] = 0,   Phi = expm(A0 d),

because ``x(t)`` carries ``w1`` both directly and, through the rear wheels, ``d`` seconds later. The
actuator power at each corner is ``P_i = u_i v_i`` (eq. 3.33, ``v_i`` the suspension stroke velocity);
for zero-mean jointly Gaussian ``u, v`` its rms is ``s_u s_v sqrt(1 + 2 rho^2)`` (eq. 3.34) and its mean
``rho s_u s_v`` (not zero, as the text says).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import scipy.linalg
from scipy.linalg.blas import dgemm
from scipy.linalg.lapack import dgeev, dgeev_lwork, dgetrf, dgetri, dgetri_lwork, dtrsyl

from ..validation import InputTypeError, finite_array, positive_finite
from ..lti.system import UnstableSystemError
from ..lti.covariance import solve_lyapunov
from ..lti.schur import real_schur
from .model import OUTPUT_NAMES, FullCar, modal_shapes
from ..road import RillRoad

HP = 745.7  # W per horsepower, for display


@dataclass(frozen=True)
class AugmentedRoadSystem:
    """The 18-state system of vehicle and road filters driven by the four white noises."""

    A0: np.ndarray        # (18, 18)
    L0: np.ndarray        # (18, 4), columns for w1..w4 (w3, w4: the delayed front noises)
    C0: np.ndarray        # (11, 18) outputs
    U0: np.ndarray        # (4, 18) actuator forces u = -G x
    V0: np.ndarray        # (4, 18) suspension stroke velocities zs'
    intensity: float      # q0
    delay: float          # d (s)
    R0: np.ndarray | None = None  # (19, 18) [C0; U0; V0] stacked (C0, U0, V0 are views of it when built here)


def variant_road(car: FullCar, road: RillRoad | None = None) -> RillRoad:
    """``road``, or the variant's own road convention: halved out-of-phase amplitude for the thesis variant.

    Parameters
    ----------
    car : FullCar
    road : RillRoad or None
        A road to use as given; None takes :meth:`RillRoad.thesis` for the thesis variant and ``RillRoad()``
        (the printed amplitudes) for the physical one.

    Returns
    -------
    RillRoad
    """
    if road is not None:
        if not isinstance(road, RillRoad):
            raise InputTypeError(f"road must be a RillRoad (or None for the variant's own road), got "
                                 f"{type(road).__name__} {road!r}"
                                 + (" (an ISO 8608 class letter: use RillRoad().matching_iso_class('C'))"
                                    if isinstance(road, str) else ""))
        return road
    return _variant_default_road(car.variant)


@functools.lru_cache(maxsize=4)
def _variant_default_road(variant: str) -> RillRoad:
    # RillRoad is frozen: one instance per variant serves every call (and keys the road-part cache)
    return RillRoad.thesis() if variant == "thesis" else RillRoad()


def augmented_system(car: FullCar, gain=None, speed_kmh: float = 80.0, road: RillRoad | None = None,
                     closed_loop=None) -> AugmentedRoadSystem:
    """Build the augmented vehicle-and-road system (eqs. 3.27-3.28) for ``u = -gain @ x``.

    ``closed_loop`` (14 x 14), if given, replaces ``A - B gain`` as the vehicle's closed-loop matrix and the
    driver's acceleration is read from its rows (the thesis' evaluation of a *designed* matrix, sec. 4.1);
    ``gain`` then only serves the power.
    """
    return _augmented(car, gain, speed_kmh, road, closed_loop)[0]


def _augmented(car, gain, speed_kmh, road, closed_loop):
    """:func:`augmented_system` and the road part it was built from (cached per road, speed and geometry)."""
    A, _, R0_vehicle, R0_road, part = _loop_and_rows(car, gain, speed_kmh, road, closed_loop)
    templates = _templates(car, part)
    A0 = templates.A0.copy()
    A0[:14, :14] = A
    R0 = np.concatenate((R0_vehicle, R0_road), axis=1)
    return AugmentedRoadSystem(A0, templates.L0, R0[:11], R0[11:15], R0[15:], part.intensity, part.delay, R0), part


def _loop_and_rows(car, gain, speed_kmh, road, closed_loop):
    """The vehicle's closed-loop matrix ``A`` (14 x 14), its coupling ``E`` to the road states (14 x 4), the
    rows ``R0 = [C0; U0; V0]`` (19 x 18) of the augmented outputs, forces and stroke velocities as their
    vehicle and road columns (19 x 14 and 19 x 4), and the road part: what :func:`rms_response` needs,
    without assembling the 18 x 18 augmented matrix. ``E`` and the road columns are read-only, and so are
    ``A`` and the vehicle columns of the passive car (views of the templates)."""
    if not isinstance(car, FullCar):
        raise InputTypeError(f"car must be a FullCar, got {type(car).__name__}")
    speed = positive_finite("speed_kmh", speed_kmh) / 3.6
    road = variant_road(car, road)
    p = car.params
    part = _road_part(road, speed, p.front_track, p.rear_track, p.wheelbase)
    templates = _templates(car, part)
    if closed_loop is None:
        # [A - B G; C - D G; -G; V0] = loop_rows - loop_inputs G in one BLAS call (its transpose, C-ordered)
        loop = templates.loop_rows if gain is None else \
            dgemm(-1.0, _checked_gain(gain).T, templates.loop_inputs.T, 1.0, templates.loop_rows.T).T
        return loop[:14], templates.E, loop[14:], templates.R0_road, part
    G = _ZERO_GAIN if gain is None else finite_array("gain", gain, (4, 14))
    A = finite_array("closed_loop", closed_loop, (14, 14))
    rows = templates.loop_rows[14:].copy()
    rows[0] = np.array([1.0, -p.driver_x, p.driver_y]) @ A[7:10]   # the driver's acceleration from A's rows
    np.negative(G, out=rows[11:15])
    return A, templates.E, rows, templates.R0_road, part


def _checked_gain(gain) -> np.ndarray:
    """``finite_array("gain", gain, (4, 14))``, without its copy for a float array of that shape: its entries
    are all finite if their sum of squares is (an overflow falls back to the full check)."""
    if type(gain) is np.ndarray and gain.dtype == np.float64 and gain.shape == (4, 14) \
            and math.isfinite(np.vdot(gain, gain)):
        return gain
    return finite_array("gain", gain, (4, 14))


class _Templates(NamedTuple):
    """What :func:`_templates` keeps per car and road part (all read-only)."""

    A0: np.ndarray           # (18, 18) augmented matrix without the loop: road filter and coupling E
    L0: np.ndarray           # (18, 4) noise input
    E: np.ndarray            # (14, 4) road-to-vehicle coupling L XF
    R0_road: np.ndarray      # (19, 4) road columns of R0 = [C0; U0; V0]: F XF in the outputs' rows
    loop_rows: np.ndarray    # (33, 14) [A; C; 0; V0's vehicle columns]
    loop_inputs: np.ndarray  # (33, 4) [B; D; I; 0]: loop_rows - loop_inputs G = [A - B G; C - D G; -G; V0]


_TEMPLATES: dict = {}
_ZERO_GAIN = np.zeros((4, 14))
_ZERO_GAIN.setflags(write=False)


def _templates(car: FullCar, part: "_RoadPart") -> _Templates:
    """The :class:`_Templates` of a car and road part: every block of the augmented matrices that does not
    depend on the loop; read-only (a caller copies what it fills in), kept for the last few cars and roads."""
    key = (id(car), id(part))
    entry = _TEMPLATES.get(key)
    if entry is None or entry[0] is not car or entry[1] is not part:
        E = car.L @ part.XF
        A0 = np.zeros((18, 18))
        A0[:14, 14:] = E
        A0[14:, 14:] = part.Ar
        L0 = np.zeros((18, 4))
        L0[14:] = part.Gr
        R0_road = np.zeros((19, 4))
        R0_road[:11] = car.F @ part.XF
        loop_rows = np.zeros((33, 14))
        loop_rows[:14], loop_rows[14:25] = car.A, car.C
        loop_rows[29:, 10:14] = modal_shapes(car.params).T
        loop_inputs = np.zeros((33, 4))
        loop_inputs[:14], loop_inputs[14:25], loop_inputs[25:29] = car.B, car.D, np.eye(4)
        templates = _Templates(A0, L0, E, R0_road, loop_rows, loop_inputs)
        for template in templates:
            template.setflags(write=False)
        if len(_TEMPLATES) >= 32:
            _TEMPLATES.pop(next(iter(_TEMPLATES)))
        entry = _TEMPLATES[key] = (car, part, templates)
    return entry[2]


def delayed_covariance(system: AugmentedRoadSystem, *, delay: bool = True, correlated: bool = True) -> np.ndarray:
    """Steady covariance of the augmented state (eq. 3.29).

    Parameters
    ----------
    delay : bool
        False treats the rear noises as simultaneous with the front ones (``Phi = I``): what ignoring the
        delay does.
    correlated : bool
        False treats the rear noises as independent of the front ones: what ignoring the front-rear
        correlation does.
    """
    A0, L0, q = system.A0, system.L0, system.intensity
    n = A0.shape[0]
    eigenvalues, V = np.linalg.eig(A0)
    worst = float(np.max(eigenvalues.real))
    if worst >= 0:
        raise UnstableSystemError(f"the closed loop is not asymptotically stable (largest pole real part "
                                  f"{worst:+.4g} rad/s): no steady rms exists")
    cross_in = np.outer(L0[:, 0], L0[:, 2]) + np.outer(L0[:, 1], L0[:, 3])

    def noise_term(phi):
        Q = L0 @ L0.T
        if correlated:
            cross = (phi if delay else np.eye(n)) @ cross_in
            Q = Q + cross + cross.T
        return q * Q

    # Fast path: one eigendecomposition gives both Phi = expm(A0 d) and the Lyapunov solution,
    # P = V [Qt_ij / -(l_i + conj(l_j))] V^H with Qt = V^-1 Q V^-H. It is used only when V is well
    # conditioned and the result passes the residual check; otherwise the Schur-based route below.
    try:
        Vinv = np.linalg.inv(V)
        well_conditioned = np.linalg.norm(V, 1) * np.linalg.norm(Vinv, 1) < 1e8
    except np.linalg.LinAlgError:
        well_conditioned = False
    if well_conditioned:
        Q = noise_term(((V * np.exp(eigenvalues * system.delay)) @ Vinv).real)
        Qt = Vinv @ Q @ Vinv.conj().T
        X = Qt / -(eigenvalues[:, None] + eigenvalues.conj()[None, :])
        P = (V @ X @ V.conj().T).real
        P = 0.5 * (P + P.T)
        residual = np.linalg.norm(A0 @ P + P @ A0.T + Q)
        if residual <= 1e-8 * (2 * np.linalg.norm(A0) * np.linalg.norm(P) + np.linalg.norm(Q)):
            return P
    return solve_lyapunov(A0, noise_term(scipy.linalg.expm(A0 * system.delay)))


def rms_response(car: FullCar, gain=None, speed_kmh: float = 80.0, road: RillRoad | None = None, *,
                 closed_loop=None) -> dict:
    """Rms of the 11 outputs and the actuator power for a random road (eqs. 3.29-3.35).

    Parameters
    ----------
    car : FullCar
        ``FullCar.thesis()`` or ``FullCar.physical()``.
    gain : array_like, shape (4, 14), optional
        State feedback ``u = -gain @ x``; None is the passive car.
    speed_kmh : float
        Forward speed (km/h), > 0.
    road : RillRoad, optional
        None takes the variant's own road: the thesis variant uses the halved out-of-phase amplitude
        (:meth:`RillRoad.thesis`), the physical variant the printed one.

    Returns
    -------
    dict
        ``{"ad": m/s^2, "zs1".."zs4", "zsav", "zt1".."zt4", "ztav": m, "power_W": W, "power_hp": hp,
        "mean_power_W": W}``.

    Raises
    ------
    UnstableSystemError
        If ``A - B gain`` (or ``closed_loop``) is not stable.
    closed_loop : array_like, shape (14, 14), optional
        Evaluate this closed-loop matrix instead of ``A - B gain`` (see :func:`augmented_system`).
    ValueError
        For a speed <= 0, a gain of the wrong shape or non-finite values.
    """
    A, E, R0_vehicle, R0_road, part = _loop_and_rows(car, gain, speed_kmh, road, closed_loop)
    result = _eigen_rms_blocks(A, E, R0_vehicle, R0_road, 11, 4, part)
    if result is not None:
        return result
    system, part = _augmented(car, gain, speed_kmh, road, closed_loop)
    return summarise(system, _structured_covariance(system, part))


@dataclass(frozen=True)
class _RoadPart:
    """What does not depend on the vehicle's loop: the road filters, their delay exponential and covariance."""

    XF: np.ndarray        # (4, 4) corner heights from the road states (eq. 3.20)
    Ar: np.ndarray        # (4, 4) road filter
    Gr: np.ndarray        # (4, 4) noise input of the filter, columns w1..w4
    Xr: np.ndarray        # (4, 4) Gr[:, 0] Gr[:, 2]' + Gr[:, 1] Gr[:, 3]': the front-rear cross term
    Phi22: np.ndarray     # expm(Ar d)
    P22: np.ndarray       # steady covariance of the road states
    Tr: np.ndarray        # real Schur form of Ar' (Ar' = Zr Tr Zr')
    Zr: np.ndarray
    intensity: float
    delay: float
    Q22: np.ndarray | None = None      # the road block of the noise term, q (Gr Gr' + Phi22 Xr + Xr' Phi22')
    mu: np.ndarray | None = None       # the road filter's poles, diag(Ar) (Ar is diagonal)
    mu_max: float = 0.0                # max(mu)
    pole_values: np.ndarray | None = None    # [mu, -mu, 0], as the fast path reads its columns' eigenvalues
    noise_columns: np.ndarray | None = None  # -q [Gr Gr' / 2, Xr'] (complex), (4, 8): the fast path's noise term
    delay_column: np.ndarray | None = None   # [[0], [d]] (complex): the exponents 0 and l d from one product


@functools.lru_cache(maxsize=128)
def _road_part(road: RillRoad, speed_m_s: float, front_track: float, rear_track: float, wheelbase: float) -> _RoadPart:
    # The road subsystem is upstream of the vehicle: its filter, expm(Ar d) and its own covariance are the
    # same for every gain, so they are computed once per (road, speed, car geometry).
    Ar, Gr = road.filter_matrices(speed_m_s, front_track)
    q, d = road.intensity(speed_m_s), wheelbase / speed_m_s
    Xr = np.outer(Gr[:, 0], Gr[:, 2]) + np.outer(Gr[:, 1], Gr[:, 3])
    Phi22 = scipy.linalg.expm(Ar * d)
    cross = Phi22 @ Xr
    Q22 = q * (Gr @ Gr.T + cross + cross.T)
    P22 = scipy.linalg.solve_continuous_lyapunov(Ar, -Q22)
    Tr, Zr = scipy.linalg.schur(Ar.T, output="real")
    parts = _RoadPart(road.xf(front_track, rear_track), Ar, Gr, Xr, Phi22, 0.5 * (P22 + P22.T), Tr, Zr, q, d,
                      Q22=Q22, mu=np.diag(Ar).copy(),
                      mu_max=float(np.diag(Ar).max()),
                      pole_values=np.concatenate((np.diag(Ar), -np.diag(Ar), [0.0])),
                      noise_columns=-q * np.concatenate([0.5 * (Gr @ Gr.T), Xr.T], axis=1).astype(complex),
                      delay_column=np.array([[0.0], [d]], dtype=complex))
    if np.count_nonzero(Ar - np.diag(np.diag(Ar))):
        raise ValueError("the road filter Ar must be diagonal (each road state a first-order filter)")
    for value in vars(parts).values():
        if isinstance(value, np.ndarray):
            value.setflags(write=False)
    return parts


def _trsyl(T1, T2, C, tranb, isgn):
    X, scale, info = dtrsyl(T1, T2, C, tranb=tranb, isgn=isgn)
    if info < 0 or scale == 0:
        raise np.linalg.LinAlgError(f"dtrsyl failed (info {info})")
    return X / scale


def _eigen_rms(system: AugmentedRoadSystem, road: "_RoadPart") -> dict | None:
    """:func:`summarise` of the covariance of eq. 3.29, computed in the eigenbasis of ``A0`` (the fast path of
    :func:`rms_response`), or None where that basis is ill conditioned.

    With ``A0 = V diag(l) V^-1`` the delay exponential is ``Phi = V diag(e^{l d}) V^-1`` and, ``A0`` being
    diagonal in the basis ``V`` (and ``A0'`` in ``V^-T``), the covariance is ``P = V X V'`` with
    ``X_ij = -(V^-1 Q V^-T)_ij / (l_i + l_j)``. The covariance of two rows ``r, s`` of the outputs is then
    ``(r V) X (s V)'``, so ``P`` itself is never formed: one eigendecomposition replaces the matrix exponential
    and the Lyapunov solve. Three structures make it cheap:

    - ``A0 = [[A, E], [0, Ar]]`` is block triangular and the road filter ``Ar = diag(m)`` is diagonal, so
      ``V = [[V1, Y], [0, I]]`` with ``A = V1 diag(l1) V1^-1`` (a 14 x 14 eigenproblem, LAPACK dgeev) and the
      road columns ``Y[:, j] = (m_j I - A)^-1 E[:, j]``; ``V^-1 = [[V1^-1, -V1^-1 Y], [0, I]]``.
    - The noise enters through the road states only: with ``Wn = V^-1[:, road]`` and
      ``V^-1 Phi = diag(e^{l d}) V^-1``, ``V^-1 Q V^-T = K + K'``, ``K = (Wn N0 / 2 + diag(e^{l d}) Wn Nx) Wn'``
      (``N0 = q Gr Gr'``, ``Nx = q Xr``), without forming ``Phi``; ``X = W / 2 + W' / 2`` with
      ``W_ij = -2 K_ij / (l_i + l_j)``, so the output covariance is the symmetric part of ``(R0 V) W (R0 V)'``.
    - ``A`` is real: its modes come in conjugate pairs, and a real mode or road pole is paired with itself, its
      two columns holding half of its row of ``V^-1`` each (:class:`_SlotLayout`). Conjugate columns give
      conjugate terms, so the real part of the sum over all columns ``i`` is twice that over the kept ones,
      one per pair.

    ``V1`` and ``V1^-1`` come from LAPACK's real eigenvector matrix ``Vr`` (a complex pair's columns hold its
    real and imaginary parts) and its inverse. The result is trusted when ``V`` is well conditioned (a bound on
    its condition number below 1e6: the rounding errors of the change of basis then stay below about
    ``1e6 eps``, some 1e-10 relative); otherwise None, and :func:`rms_response` takes the Schur-based route
    (:func:`_structured_covariance`).
    """
    A0 = system.A0
    n = A0.shape[0] - 4
    return _eigen_rms_blocks(A0[:n, :n], A0[:n, n:], system.R0[:, :n], system.R0[:, n:], system.C0.shape[0],
                             system.U0.shape[0], road)


def _eigen_rms_blocks(A, E, R0_vehicle, R0_road, k, m, road) -> dict | None:
    """:func:`_eigen_rms` from the blocks: the loop ``A`` (n x n), the coupling ``E`` (n x 4) and the rows
    ``R0`` (k outputs, m forces, m stroke velocities) as their vehicle (n) and road (4) columns; the delay is
    the road part's."""
    n, r = A.shape[0], road.mu.size
    lwork = _LWORK.get(n)
    if lwork is None:
        lwork = _LWORK[n] = (max(int(dgeev_lwork(n, compute_vl=0, compute_vr=1)[0]), 4 * n),
                             max(int(dgetri_lwork(n)[0]), n))
    # a Fortran-ordered copy (LAPACK's layout) may be overwritten; f2py's own conversion of the slice is slower.
    # The LAPACK wrappers' options are passed by position (f2py parses keywords slowly): here compute_vl=0,
    # compute_vr=1, lwork, overwrite_a=1
    wr, wi, _, vr, info = dgeev(np.array(A, order="F"), 0, 1, lwork[0], 1)
    if info != 0:
        return None
    worst = max(wr.tolist())
    if not (worst < 0 and road.mu_max < 0):
        worst = max(worst, road.mu_max)
        raise UnstableSystemError(f"the closed loop is not asymptotically stable (largest pole real part "
                                  f"{worst:+.4g} rad/s): no steady rms exists")
    layout = _slot_layout(wi, r)
    h = layout.size
    kept = h + r
    # A complex view of the (re, im) layout reads a pair's columns x, y of Vr as x + i y and its rows u, v of
    # Vr^-1 as u + i v. The kept member of a pair is l with Im l < 0: eigenvector x - i y, row (u + i v) / 2 of
    # V1^-1 (T^-1 Vr^-1 with T = [[1, 1], [i, -i]] on the pair).
    plus_rows = layout.interleave(np.dot(R0_vehicle, vr)).view(complex)   # R0 (x + i y), (19, h)
    lu, piv, info = dgetrf(vr, 1)                                         # overwrite_a=1
    if info != 0:
        return None
    vr_inv, info = dgetri(lu, piv, lwork[1], 1)                           # lwork, overwrite_lu=1
    if info != 0:
        return None
    inverse_E = layout.interleave(np.dot(E.T, vr_inv.T)).view(complex)    # ((u + i v) E)', (4, h)
    # the columns' eigenvalues (see _SlotLayout), then the road poles negated, so that one sum gives the
    # denominators l_i + l_j of W (i kept) and l_i - m_j of V1^-1 Y
    lam = np.concatenate((wr, wi, road.pole_values)).take(layout.eigenvalue_index).view(complex)
    columns = 2 * kept
    denominators = lam[:kept, None] + lam                                 # (kept, columns + 4)
    # Wn2 = 2 V^-1[:, road] per column: (u + i v) E / (l - m_j) for a kept vehicle mode (V1^-1 Y needs no
    # solve; a real mode's two columns hold half of its row each), the identity for the road poles (in the
    # template). Wn2 and R0 V share one array, so that one conjugation completes the other members of both.
    basis = _basis_template(r, R0_vehicle.shape[0], h).copy()
    Wn2, rows = basis[:r], basis[r:]
    np.divide(inverse_E, denominators[:h, columns:].T, out=Wn2[:, :h])
    np.conjugate(plus_rows, out=rows[:, :h])
    # the road poles' eigenvectors [Y; I] are real: R0 [Y; I] = R0_road + R0_vehicle Y with
    # Y = V1 (V1^-1 Y) = -Re(V1 Wn2) over the kept modes (the imaginary parts stay the template's zeros)
    np.subtract(R0_road, np.dot(rows[:, :h], Wn2[:, :h].T).real, out=rows.real[:, h:kept])
    np.conjugate(basis[:, :kept], out=basis[:, kept:])
    # LAPACK normalises each eigenvector of A to unit length, so ||V1||_F^2 <= 2 n and ||Y||_F^2 <= 2 n ||V1^-1 Y||_F^2:
    # ||V||_F^2 <= 2 n (1 + ||V1^-1 Y||_F^2) + 4 and ||V^-1||_F^2 = ||V1^-1||_F^2 + ||V1^-1 Y||_F^2 + 4, where
    # ||V1^-1||_F^2 = ||T^-1 Vr^-1||_F^2 <= ||Vr^-1||_F^2 (T^-1 weighs the squared rows of Vr^-1 by 1 or 1/2) and
    # ||V1^-1 Y||_F^2 + 4 = ||V^-1[:, road]||_F^2 <= ||Wn2||_F^2 / 2 (equal without complex pairs, 2 x as large
    # for a pair's terms)
    wn2 = _fro2(Wn2) / 2
    if not (2 * n * (wn2 - 3) + 4) * (_fro2(vr_inv.T) + wn2) < 1e12:
        return None
    # W over the kept rows, doubled (for the other members), is -(Wn2 N0 / 2 + diag(e^{l d}) Wn2 Nx) Wn2' / (l_i + l_j)
    # in Wn2; -[N0 / 2, Nx'] times [Wn2; Wn2 diag(e^{l d})]' (kept columns) gives its left factor in one product
    delays = np.exp(lam[:kept] * road.delay_column)                      # [1; e^{l d}], (2, kept)
    stacked = Wn2[:, :kept] * delays[:, None, :]                         # (2, 4, kept)
    W = np.dot(np.dot(road.noise_columns, stacked.reshape(2 * r, kept)).T, Wn2)   # (kept, columns)
    W /= denominators[:, :columns]
    # Re((R0 V)_kept W (R0 V)'): R0 P R0' is its symmetric part
    Z = np.dot(np.dot(rows[:, :kept], W), rows.T).real
    return _summary_of_entries(Z.take(_needed_entries(k, m)).tolist(), k, m)


@functools.lru_cache(maxsize=8)
def _needed_entries(k: int, m: int) -> np.ndarray:
    """Flat indices, in a (k + 2 m) square matrix, of its diagonal, then of the force-stroke entries
    ``(k + i, k + m + i)`` and the stroke-force ones ``(k + m + i, k + i)`` of the m corners."""
    size, corners = k + 2 * m, np.arange(m)
    index = np.concatenate((np.arange(size) * (size + 1), (k + corners) * size + k + m + corners,
                            (k + m + corners) * size + k + corners))
    index.setflags(write=False)
    return index


_BASIS_TEMPLATES: dict = {}


def _basis_template(road_states: int, rows: int, slot_pairs: int) -> np.ndarray:
    """Zeros, except for the identity in the road poles' columns of the first ``road_states`` rows (read-only)."""
    key = (road_states, rows, slot_pairs)
    template = _BASIS_TEMPLATES.get(key)
    if template is None:
        kept = slot_pairs + road_states
        template = np.zeros((road_states + rows, 2 * kept), dtype=complex)
        template[:road_states, slot_pairs:kept] = template[:road_states, kept + slot_pairs:] = np.eye(road_states)
        template.setflags(write=False)
        _BASIS_TEMPLATES[key] = template
    return template


def _fro2(M: np.ndarray) -> float:
    return float(np.vdot(M, M).real)


_LWORK: dict = {}  # dgeev's and dgetri's workspace sizes per order n


@dataclass(frozen=True)
class _SlotLayout:
    """The columns of the fast path's basis for one pattern of LAPACK's (dgeev's) eigenvalues of the n x n loop:
    the kept modes, one per slot pair, and the r road poles, then the other members in the same order.

    A complex pair ``l, conj(l)`` (consecutive, ``Im l > 0`` first, eigenvectors ``x +- i y`` stored as the real
    columns ``x, y``) is a slot pair, its kept member ``l`` with ``Im l < 0``; a real mode (eigenvector ``x``,
    imaginary part ``y = 0``) or a road pole pairs with itself. ``interleave`` puts LAPACK's columns in the
    (re, im) layout of the slot pairs; ``eigenvalue_index`` reads the columns' eigenvalues (as (re, im) pairs),
    then the road poles negated, from ``[wr, wi, mu, -mu, 0]``.
    """

    size: int                     # h: slot pairs of the loop
    slots: np.ndarray | None      # LAPACK column j -> its column in the (re, im) layout; None: LAPACK's own
    eigenvalue_index: np.ndarray  # (2 (2 h + 3 r),)

    def interleave(self, X: np.ndarray) -> np.ndarray:
        """``X``'s columns (LAPACK's order) in the (re, im) layout: per slot pair its real column and its
        imaginary one (zero for a real mode), so that ``.view(complex)`` reads ``x + i y`` per slot pair."""
        if self.slots is None:
            return X
        out = np.zeros((X.shape[0], 2 * self.size))
        out[:, self.slots] = X
        return out


_SLOT_LAYOUTS: dict = {}


def _slot_layout(wi: np.ndarray, road_states: int) -> _SlotLayout:
    """The :class:`_SlotLayout` of the imaginary parts ``wi`` of dgeev's eigenvalues (cached per pattern)."""
    n = wi.size
    # without a real mode the pattern is LAPACK's pairs (0, 1), (2, 3)...: no need to read it
    key = (n if np.count_nonzero(wi) == n else (wi > 0).tobytes(), road_states)
    layout = _SLOT_LAYOUTS.get(key)
    if layout is None:
        slots, kept, others = np.empty(n, dtype=np.intp), [], []
        for j in range(n):
            if wi[j] > 0:                        # a complex pair (j, j + 1)
                slots[j:j + 2] = 2 * len(kept), 2 * len(kept) + 1
                kept.append(j + 1)
                others.append(j)
            elif wi[j] == 0:                     # a real mode, with a zero imaginary column
                slots[j] = 2 * len(kept)
                kept.append(j)
                others.append(j)
        # (re, im) places in [wr, wi, mu, -mu, 0] of the kept modes, the road poles, the other members, the road
        # poles again and the negated ones
        zero = np.full(road_states, 2 * n + 2 * road_states)
        road, negated = 2 * n + np.arange(road_states), 2 * n + road_states + np.arange(road_states)
        kept, others = np.array(kept), np.array(others)
        index = np.concatenate([np.column_stack(places).ravel() for places in
                                ((kept, n + kept), (road, zero), (others, n + others), (road, zero), (negated, zero))])
        layout = _SlotLayout(len(kept), None if 2 * len(kept) == n else slots, index)
        for array in (layout.slots, layout.eigenvalue_index):
            if array is not None:
                array.setflags(write=False)
        if len(_SLOT_LAYOUTS) >= 64:
            _SLOT_LAYOUTS.clear()
        _SLOT_LAYOUTS[key] = layout
    return layout


def _assemble(A0, P11, P12, Q12, road):
    """The 18 x 18 covariance from its blocks, or None when the residual of eq. 3.29 is not small."""
    n = A0.shape[0] - 4
    P = np.empty_like(A0)
    P[:n, :n] = P11
    P[:n, :n] += P11.T
    P[:n, :n] *= 0.5
    P[:n, n:] = P12
    P[n:, :n] = P12.T
    P[n:, n:] = road.P22
    R = A0 @ P
    R += R.T
    R[:n, n:] += Q12
    R[n:, :n] += Q12.T
    R[n:, n:] += road.Q22
    scale = 2 * _fro(A0) * _fro(P) + _fro(Q12) * 1.5 + _fro(road.Q22)
    return P if _fro(R) <= 1e-8 * scale else None


def _fro(M: np.ndarray) -> float:
    return float(np.sqrt(np.vdot(M, M).real)) if M.flags.c_contiguous or M.flags.f_contiguous else float(np.linalg.norm(M))


def _structured_covariance(system: AugmentedRoadSystem, road: _RoadPart) -> np.ndarray:
    """Eq. 3.29 solved block by block (Bartels-Stewart on one real Schur form of the vehicle's loop).

    With ``A0 = [[A, E], [0, Ar]]`` (vehicle over road states) the delay exponential is block triangular,
    ``Phi = [[Phi11, Phi12], [0, Phi22]]``, and only its road columns enter the noise term; ``Phi12`` solves
    ``A Phi12 - Phi12 Ar = Phi11 E - E Phi22``. The covariance blocks follow from
    ``Ar P22 + P22 Ar' + Q22 = 0`` (cached), ``A P12 + P12 Ar' + E P22 + Q12 = 0`` and
    ``A P11 + P11 A' + E P12' + P12 E' = 0``. One Schur form of ``A`` serves the three equations; its
    diagonal gives the stability check (the real parts of the poles). A residual check on the whole
    18 x 18 equation guards the result; if it fails, the general route :func:`delayed_covariance` is used.
    """
    A0 = system.A0
    n = A0.shape[0] - 4
    A, E = A0[:n, :n], A0[:n, n:]
    try:
        T, Z, _ = real_schur(A)
    except np.linalg.LinAlgError:
        return delayed_covariance(system)
    worst = float(np.max(np.diag(T)))  # real parts of the poles (2 x 2 blocks are standardised)
    if not worst < 0:
        raise UnstableSystemError(f"the closed loop is not asymptotically stable (largest pole real part "
                                  f"{worst:+.4g} rad/s): no steady rms exists")
    try:
        Phi11 = scipy.linalg.expm(A * road.delay)
        Zt, Zr, Tr = Z.T, road.Zr, road.Tr
        # A Phi12 - Phi12 Ar = R  ->  T Y - Y (Zr Tr Zr')' ... in Schur bases: Y = Z' Phi12 Zr~ with Ar = Zr Tr' Zr'
        R = Phi11 @ E - E @ road.Phi22
        Y = _trsyl(T, Tr, Zt @ R @ Zr, "T", -1)
        Phi12 = Z @ Y @ Zr.T
        Q12 = road.intensity * Phi12 @ road.Xr
        Y = _trsyl(T, Tr, Zt @ (-(E @ road.P22 + Q12)) @ Zr, "N", 1)
        P12 = Z @ Y @ Zr.T
        W = E @ P12.T
        Y = _trsyl(T, T, Zt @ (-(W + W.T)) @ Z, "T", 1)
        P11 = Z @ Y @ Zt
    except np.linalg.LinAlgError:
        return delayed_covariance(system)
    P = _assemble(A0, P11, P12, Q12, road)  # None: the residual of the whole equation is not small
    return P if P is not None else delayed_covariance(system)


def summarise(system: AugmentedRoadSystem, P: np.ndarray) -> dict:
    """The rms outputs and power from the steady covariance ``P`` of an augmented system.

    Parameters
    ----------
    system : AugmentedRoadSystem
        From :func:`augmented_system`.
    P : numpy.ndarray, shape (18, 18)
        Its steady covariance (:func:`delayed_covariance`).

    Returns
    -------
    dict
        As :func:`rms_response`: the 11 outputs (m/s^2, m), ``power_W``, ``power_hp`` and ``mean_power_W``
        (``E[u v]`` summed over the corners; > 0: the actuators deliver power on average).
    """
    UP = system.U0 @ P
    return _summary(((system.C0 @ P) * system.C0).sum(axis=1).tolist(), (UP * system.U0).sum(axis=1).tolist(),
                    ((system.V0 @ P) * system.V0).sum(axis=1).tolist(), (UP * system.V0).sum(axis=1).tolist())


def _summary_of_entries(entries: list, k: int, m: int) -> dict:
    """:func:`_summary` from the fast path's entries: the k + 2 m variances (outputs, forces, stroke velocities),
    then the m force-stroke and the m stroke-force covariances (their mean is the covariance)."""
    size = k + 2 * m
    cross = [0.5 * (a + b) for a, b in zip(entries[size:size + m], entries[size + m:])]
    return _summary(entries[:k], entries[k:k + m], entries[k + m:size], cross)


def _summary(output_variances, su2, sv2, cov) -> dict:
    """The dict of :func:`rms_response` from the output variances and, per corner, the variances of force
    ``su2`` and stroke velocity ``sv2`` and their covariance ``cov`` (lists of Python floats; a handful of
    numbers, so plain floats are quicker than arrays)."""
    out = {name: math.sqrt(v) if v > 0 else 0.0 for name, v in zip(OUTPUT_NAMES, output_variances)}
    power = 0.0
    mean_power = 0.0
    for u2, v2, c in zip(su2, sv2, cov):
        p2 = u2 * v2 + 2 * c * c                       # s_u^2 s_v^2 (1 + 2 rho^2)
        power += math.sqrt(p2) if p2 > 0 else 0.0
        mean_power += c
    out["power_W"] = power
    out["power_hp"] = power / HP
    out["mean_power_W"] = mean_power
    return out


def rms_frequency_domain(car: FullCar, gain=None, speed_kmh: float = 80.0, road: RillRoad | None = None,
                         max_hz: float = 5000.0, points: int = 40000) -> dict:
    """The output rms by integrating the spectral density over frequency (a check of eq. 3.29).

    ``y(jw) = H(jw) [w_f + exp(-jwd) w_r]`` with the front white noises ``w_f`` (intensity q0):
    ``var y = (1/pi) int_0^inf |H_f + exp(-jwd) H_r|^2 q0 dw`` summed over the two front noises.
    """
    from ..lti.system import LinearSystem
    from ..lti.frequency import frequency_response

    system = augmented_system(car, gain, speed_kmh, road)
    sys = LinearSystem(system.A0, system.L0, system.C0, np.zeros((11, 4)))
    f = np.concatenate([[0.0], np.geomspace(1e-4, max_hz, points)])
    H = frequency_response(sys, f)  # (11, 4, k)
    delay = np.exp(-2j * np.pi * f * system.delay)
    Heff = np.stack([H[:, 0] + delay * H[:, 2], H[:, 1] + delay * H[:, 3]], axis=1)
    density = np.sum(np.abs(Heff) ** 2, axis=1) * system.intensity  # (11, k), per rad/s, two-sided
    w = 2 * np.pi * f
    variance = np.trapezoid(density, w, axis=1) / np.pi
    return {name: float(np.sqrt(v)) for name, v in zip(OUTPUT_NAMES, variance)}


def rms_monte_carlo(car: FullCar, gain=None, speed_kmh: float = 80.0, road: RillRoad | None = None,
                    duration_s: float = 400.0, dt: float = 2e-3, seed: int = 0) -> dict:
    """The output rms from a seeded simulation with a true delay line between front and rear noises.

    The augmented system is discretised exactly for inputs held over each step; the rear noises are the
    front samples shifted by ``round(d / dt)`` steps (the delay is rounded to the step).
    """
    system = augmented_system(car, gain, speed_kmh, road)
    dt = positive_finite("dt", dt)
    n = int(round(positive_finite("duration_s", duration_s) / dt))
    shift = int(round(system.delay / dt))
    rng = np.random.default_rng(seed)
    front = rng.normal(0.0, np.sqrt(system.intensity / dt), (n + shift, 2))
    w = np.hstack([front[shift:], front[:n]])  # rear = front delayed by `shift` steps
    nx = system.A0.shape[0]
    M = np.zeros((nx + 4, nx + 4))
    M[:nx, :nx], M[:nx, nx:] = system.A0, system.L0
    E = scipy.linalg.expm(M * dt)
    Ad, Bd = E[:nx, :nx], E[:nx, nx:]
    forcing = w @ Bd.T
    x = np.zeros(nx)
    skip = int(5.0 / dt)
    C0 = system.C0
    states = np.empty((n, nx))
    for k in range(n):
        states[k] = x
        x = Ad @ x + forcing[k]
    y = states[skip:] @ C0.T
    mean_squares = np.mean(y**2, axis=0)
    return {name: float(np.sqrt(v)) for name, v in zip(OUTPUT_NAMES, mean_squares)}


def cg_acceleration_rms(car: FullCar, gain=None, speed_kmh: float = 80.0, road: RillRoad | None = None) -> float:
    """Rms vertical acceleration of the sprung mass at its c.g., ``h''`` (m/s^2), as in fig. 4.13.

    Parameters are those of :func:`rms_response`. ``h''`` is the row of ``h'`` in the augmented system's
    matrix (the closed loop's row over the vehicle states, ``L XF`` over the road states).
    """
    system, part = _augmented(car, gain, speed_kmh, road, None)
    P = _structured_covariance(system, part)
    row = system.A0[7]
    return float(np.sqrt(max(row @ P @ row, 0.0)))


_summarise = summarise  # former private name
_default_road = variant_road  # former private name
