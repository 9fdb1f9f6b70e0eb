"""The eigenbasis fast path of rms_response and its helpers, each against an independent computation."""

import re

import numpy as np
import pytest
import scipy.linalg
from scipy.linalg.lapack import dgeev

from suspension_lib import FullCar, UnstableSystemError, rms_response
from suspension_lib.full_car import OUTPUT_NAMES, loop_matrices, modal_shapes
from suspension_lib.full_car import random_response as rr
from suspension_lib.full_car.lqr_studies import penalized_lqr
from suspension_lib.validation import finite_array

THESIS, PHYSICAL = FullCar.thesis(), FullCar.physical()
LQR_WEIGHTS = ([140.0, 400.0, 4e4, 1e-3], [1e-3, 1e6, 1e8, 1e-3])


def lyapunov_summary(system):
    """rms_response's dict the straightforward way: expm for the delay, scipy's Lyapunov solver on the 18 x 18
    system, the output rows' covariance from the full P."""
    L0 = system.L0
    cross = scipy.linalg.expm(system.A0 * system.delay) @ (np.outer(L0[:, 0], L0[:, 2]) + np.outer(L0[:, 1], L0[:, 3]))
    P = scipy.linalg.solve_continuous_lyapunov(system.A0, -system.intensity * (L0 @ L0.T + cross + cross.T))
    Y = system.R0 @ P @ system.R0.T
    out = dict(zip(OUTPUT_NAMES, np.sqrt(np.diag(Y)[:11])))
    su2, sv2, cov = np.diag(Y)[11:15], np.diag(Y)[15:], np.diag(Y[11:15, 15:])
    out["power_W"] = float(np.sum(np.sqrt(su2 * sv2 + 2 * cov**2)))
    out["power_hp"] = out["power_W"] / rr.HP
    out["mean_power_W"] = float(np.sum(cov))
    return out


def assert_same(got, expected, rtol=1e-9):
    assert set(got) == set(expected)
    for key in expected:
        assert got[key] == pytest.approx(expected[key], rel=rtol, abs=1e-15), key


def loop_with_real_modes(split_pairs):
    """The passive thesis loop with the complex pairs at LAPACK positions ``split_pairs`` made real modes (same
    eigenvectors, the pair's 2 x 2 block replaced by two real eigenvalues)."""
    A = THESIS.A
    wr, wi, _, vr, _ = dgeev(np.array(A, order="F"))
    blocks = np.diag(wr)
    for j in np.flatnonzero(wi > 0):
        blocks[j, j + 1], blocks[j + 1, j] = wi[j], -wi[j]
    for j in split_pairs:
        blocks[j:j + 2, j:j + 2] = np.diag([wr[j] - 0.5 * wi[j], wr[j] - 0.1 * wi[j]])
    return vr @ blocks @ np.linalg.inv(vr)


@pytest.mark.parametrize("car", [THESIS, PHYSICAL], ids=["thesis", "physical"])
@pytest.mark.parametrize("weights", [None, *LQR_WEIGHTS], ids=["passive", "lqr", "lqr_stiff"])
@pytest.mark.parametrize("speed", [20.0, 140.0])
def test_fast_path_equals_lyapunov_solve_of_the_augmented_system(car, weights, speed):
    gain = None if weights is None else penalized_lqr(car, weights).gain
    system, part = rr._augmented(car, gain, speed, None, None)
    fast = rr._eigen_rms(system, part)
    assert fast is not None
    assert_same(fast, lyapunov_summary(system))
    assert rms_response(car, gain, speed) == fast


@pytest.mark.parametrize("split_pairs", [[2], [4, 8, 12]])
def test_fast_path_with_real_modes_among_the_pairs(split_pairs):
    closed_loop = loop_with_real_modes(split_pairs)
    wi = dgeev(np.array(closed_loop, order="F"))[1]
    assert np.count_nonzero(wi == 0) == 2 * len(split_pairs)
    assert rr._slot_layout(wi, 4).slots is not None          # the (re, im) layout is not LAPACK's own
    system, part = rr._augmented(THESIS, None, 80.0, None, closed_loop)
    fast = rr._eigen_rms(system, part)
    assert fast is not None
    assert_same(fast, lyapunov_summary(system), rtol=1e-8)


@pytest.mark.parametrize("split_pairs", [[], [2], [0, 6], [4, 8, 12]])
def test_slot_layout_reads_eigenvectors_and_eigenvalues(split_pairs):
    A = loop_with_real_modes(split_pairs)
    wr, wi, _, vr, _ = dgeev(np.array(A, order="F"))
    n, r = A.shape[0], 3
    layout = rr._slot_layout(wi, r)
    assert (layout.slots is None) == (not split_pairs)
    assert layout.size == n // 2 + len(split_pairs)
    plus = layout.interleave(np.ascontiguousarray(vr)).view(complex)   # x + i y per slot pair: conj is the kept one
    mu = np.array([-1.0, -2.0, -3.0])
    lam = np.concatenate((wr, wi, mu, -mu, [0.0])).take(layout.eigenvalue_index).view(complex)
    h = layout.size
    kept, others = lam[:h], lam[h + r:2 * h + r]
    np.testing.assert_allclose(A @ plus.conj(), plus.conj() * kept, atol=1e-10 * np.abs(A).max())
    np.testing.assert_allclose(others, kept.conj())
    np.testing.assert_array_equal(lam[h:h + r], mu)
    np.testing.assert_array_equal(lam[2 * h + r:2 * h + 2 * r], mu)
    np.testing.assert_array_equal(lam[2 * h + 2 * r:], -mu)
    # every eigenvalue once among the kept modes and the other members of the complex pairs
    eigenvalues = np.concatenate((kept, others[kept.imag != 0]))
    np.testing.assert_allclose(np.sort_complex(eigenvalues), np.sort_complex(np.linalg.eigvals(A)), rtol=1e-9)
    # the rows of Vr^-1 read the same way give twice the kept member's row of V1^-1 (half for a real mode)
    V1 = np.concatenate((plus.conj(), plus[:, kept.imag != 0]), axis=1)
    rows = layout.interleave(np.ascontiguousarray(np.linalg.inv(vr).T)).view(complex).T
    inverse = np.concatenate((rows * np.where(kept.imag != 0, 0.5, 1.0)[:, None],
                              (0.5 * rows[kept.imag != 0]).conj()))
    np.testing.assert_allclose(inverse @ V1, np.eye(n), atol=1e-9)


def test_unstable_loop_names_its_largest_real_part():
    closed_loop = loop_with_real_modes([2]) + 9.0 * np.eye(14)
    largest = np.linalg.eigvals(closed_loop).real.max()
    assert largest > 0
    with pytest.raises(UnstableSystemError, match=re.escape(f"{largest:+.4g} rad/s")):
        rms_response(THESIS, closed_loop=closed_loop)


def test_nearly_defective_loop_steps_aside_to_the_general_route():
    """Eigenvalues 1e-7 rad/s apart in a 14 x 14 near-Jordan block: the eigenvector matrix is very ill
    conditioned, the fast path declines and rms_response gives the covariance route's answer."""
    closed_loop = -5.0 * np.eye(14) + np.diag(np.ones(13), 1) + np.diag(1e-7 * np.arange(14))
    system, part = rr._augmented(THESIS, None, 80.0, None, closed_loop)
    assert rr._eigen_rms(system, part) is None
    expected = rr.summarise(system, rr.delayed_covariance(system))
    assert_same(rms_response(THESIS, closed_loop=closed_loop), expected, rtol=1e-6)


def test_loop_templates_give_the_closed_loop_rows():
    gain = penalized_lqr(THESIS, LQR_WEIGHTS[0]).gain
    system, part = rr._augmented(THESIS, gain, 80.0, None, None)
    templates = rr._templates(THESIS, part)
    loop = templates.loop_rows - templates.loop_inputs @ gain
    A, C = loop_matrices(THESIS, gain)
    np.testing.assert_allclose(loop[:14], A, rtol=1e-13, atol=1e-9)
    np.testing.assert_allclose(loop[14:25], C, rtol=1e-13, atol=1e-9)
    np.testing.assert_array_equal(loop[25:29], -gain)
    np.testing.assert_array_equal(loop[29:, 10:14], modal_shapes(THESIS.params).T)
    np.testing.assert_array_equal(loop[29:, :10], 0.0)
    # _loop_and_rows' BLAS call gives the same rows, and the augmented system is built from them
    A_fast, E, R0_vehicle, R0_road, _ = rr._loop_and_rows(THESIS, gain, 80.0, None, None)
    np.testing.assert_allclose(A_fast, A, rtol=1e-13, atol=1e-9)
    np.testing.assert_allclose(R0_vehicle, loop[14:], rtol=1e-13, atol=1e-9)
    np.testing.assert_array_equal(system.A0[:14, 14:], E)
    np.testing.assert_array_equal(system.R0[:, 14:], R0_road)
    np.testing.assert_array_equal(R0_road[11:], 0.0)
    for template in templates:
        assert not template.flags.writeable


@pytest.mark.parametrize("bad", [np.full((4, 14), np.nan), np.full((4, 14), np.inf), np.ones((4, 13)),
                                 np.ones((4, 14), dtype=complex), np.ones((4, 14), dtype=bool), "1", None,
                                 [[1.0] * 14] * 3, np.ones((4, 14), dtype=np.float32) * np.float32("nan")])
def test_checked_gain_raises_as_finite_array(bad):
    with pytest.raises(ValueError) as expected:
        finite_array("gain", bad, (4, 14))
    with pytest.raises(type(expected.value), match=f"^{re.escape(str(expected.value))}$"):
        rr._checked_gain(bad)
    if bad is not None:                                        # None is the passive car
        with pytest.raises(type(expected.value), match=f"^{re.escape(str(expected.value))}$"):
            rms_response(THESIS, bad)


@pytest.mark.parametrize("good", [np.ones((4, 14)), np.full((4, 14), 1e200), [[0.5] * 14] * 4,
                                  np.ones((4, 14), dtype=int), np.asfortranarray(np.ones((4, 14)))])
def test_checked_gain_accepts_what_finite_array_accepts(good):
    np.testing.assert_array_equal(rr._checked_gain(good), finite_array("gain", good, (4, 14)))


def test_needed_entries_pick_the_diagonal_and_the_corner_cross_terms():
    k, m = 5, 3
    Z = np.arange((k + 2 * m) ** 2, dtype=float).reshape(k + 2 * m, k + 2 * m) ** 1.5
    entries = Z.take(rr._needed_entries(k, m))
    np.testing.assert_array_equal(entries[:k + 2 * m], np.diag(Z))
    np.testing.assert_array_equal(entries[k + 2 * m:k + 3 * m], np.diag(Z[k:k + m, k + m:]))
    np.testing.assert_array_equal(entries[k + 3 * m:], np.diag(Z[k + m:, k:k + m]))


def test_basis_template_holds_the_road_identity_twice():
    r, rows, h = 4, 19, 7
    template = rr._basis_template(r, rows, h)
    expected = np.zeros((r + rows, 2 * (h + r)), dtype=complex)
    expected[:r, h:h + r] = expected[:r, 2 * h + r:] = np.eye(r)
    np.testing.assert_array_equal(template, expected)
    assert not template.flags.writeable


def test_summary_of_entries_equals_summarise():
    gain = penalized_lqr(THESIS, LQR_WEIGHTS[0]).gain
    system, _ = rr._augmented(THESIS, gain, 80.0, None, None)
    P = rr.delayed_covariance(system)
    Y = system.R0 @ P @ system.R0.T
    Y[11:15, 15:] += 1e-3 * np.eye(4)   # an unsymmetric pair of cross terms: the entries hold both, their mean counts
    Y[15:, 11:15] -= 1e-3 * np.eye(4)
    entries = Y.take(rr._needed_entries(11, 4)).tolist()
    assert_same(rr._summary_of_entries(entries, 11, 4), rr.summarise(system, P), rtol=1e-12)
