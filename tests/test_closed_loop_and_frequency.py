"""Closed loops, batched frequency responses and covariance."""

import control
import numpy as np
import pytest
import scipy.integrate

from suspension_lib import (LinearSystem, QuarterCar, UnstableSystemError, frequency_response, solve_lyapunov,
                            state_feedback, white_noise_rms)
from suspension_lib.lti.covariance import LyapunovError
from suspension_lib.lti.frequency import asymptote_coefficient, log_frequencies, magnitude_db, slope_db_per_decade

CAR = QuarterCar()
GAIN = np.array([-6325.3, 483.68, 1570.9, 382.25])  # an LQR gain of chapter 2 (p = 1e-5)


def test_frequency_response_equals_python_control():
    loop = CAR.closed_loop(GAIN)
    f = log_frequencies(0.01, 1000.0, 50)
    ours = frequency_response(loop, f)
    theirs = control.frequency_response(loop.to_control(), 2 * np.pi * f)
    np.testing.assert_allclose(ours, theirs.complex.reshape(ours.shape), rtol=1e-10, atol=1e-14)


def test_frequency_response_keeps_order_and_shape():
    f = np.array([10.0, 1.0, 5.0])
    h = frequency_response(CAR.closed_loop(), f)
    assert h.shape == (3, 1, 3)
    np.testing.assert_allclose(h[:, :, 1], frequency_response(CAR.closed_loop(), [1.0])[:, :, 0])


@pytest.mark.parametrize("bad", [[-1.0], [np.nan], [[1.0, 2.0]]])
def test_frequency_response_rejects_bad_frequencies(bad):
    with pytest.raises(ValueError, match="frequency_hz"):
        frequency_response(CAR.closed_loop(), bad)


def test_frequency_on_a_pole_raises():
    integrator = LinearSystem([[0.0]], [[1.0]], [[1.0]], [[0.0]])
    with pytest.raises(ValueError, match="pole"):
        frequency_response(integrator, [0.0])


def test_magnitude_db_rejects_exact_zero():
    with pytest.raises(ValueError, match="-inf"):
        magnitude_db([1.0, 0.0])


@pytest.mark.parametrize("output, low, high", [("as", 20, -40), ("sd", 20, -60), ("td", 20, -20)])
def test_asymptote_slopes(output, low, high):
    loop = CAR.closed_loop()
    assert slope_db_per_decade(loop, output, 1e-4) == pytest.approx(low, abs=0.01)
    assert slope_db_per_decade(loop, output, 1e5) == pytest.approx(high, abs=0.01)


def test_asymptote_coefficient_eq_2_11():
    assert asymptote_coefficient(CAR.closed_loop(), "as", 1e-5, 1) == pytest.approx(1.0, rel=1e-6)


def test_static_compensator_equals_state_feedback():
    static = LinearSystem(np.zeros((0, 0)), np.zeros((0, 4)), np.zeros((1, 0)), GAIN[None, :])
    via_compensator = CAR.compensated_loop(static, np.eye(4), include_control=True)
    direct = CAR.closed_loop(GAIN, include_control=True)
    f = log_frequencies(0.1, 100.0, 20)
    np.testing.assert_allclose(frequency_response(via_compensator, f), frequency_response(direct, f), rtol=1e-12)


def test_dynamic_compensator_matches_python_control_interconnection():
    # K(s) = 2000 (s + 5) / (s + 50) measuring sprung velocity, u = -K y
    k = control.ss(control.tf([2000.0, 10000.0], [1.0, 50.0]))
    comp = LinearSystem(k.A, k.B, k.C, k.D)
    loop = CAR.compensated_loop(comp, "vs")
    # python-control 0.10 cannot close one channel of a MIMO plant with feedback(); interconnect does it
    kk = control.ss(k.A, k.B, -k.C, -k.D, inputs=["ym"], outputs=["u"])
    plant_all = control.ss(CAR.A, np.hstack([CAR.B, CAR.L]), np.vstack([CAR.C, CAR.measurement_matrix("vs")]),
                           np.vstack([np.hstack([CAR.D, np.zeros((3, 1))]), np.zeros((1, 2))]),
                           inputs=["u", "w"], outputs=["as", "sd", "td", "ym"])
    ic = control.interconnect([plant_all, kk], inplist=["w"], outlist=["as", "sd", "td"])
    f = log_frequencies(0.1, 100.0, 20)
    theirs = control.frequency_response(ic, 2 * np.pi * f).complex.reshape(3, 1, -1)
    np.testing.assert_allclose(frequency_response(loop, f), theirs, rtol=1e-9)


def test_measured_state_must_exist():
    with pytest.raises(ValueError, match="unknown measured state 'as'"):
        CAR.measurement_matrix("as")


def test_white_noise_rms_against_frequency_integral():
    loop = CAR.closed_loop(GAIN)
    rms = white_noise_rms(loop, 2.5)
    for i, name in enumerate(loop.output_names):
        output = loop.output(name)  # built once per output, not once per quadrature point (~3200 of them)

        def integrand(w):
            return abs(frequency_response(output, [w / (2 * np.pi)])[0, 0, 0]) ** 2

        total = 0.0
        edges = [0, 1, 10, 100, 1000, 1e4, np.inf]
        for a, b in zip(edges[:-1], edges[1:]):
            total += scipy.integrate.quad(integrand, a, b, limit=400, epsabs=0, epsrel=1e-10)[0]
        variance = 2.5 * 2 * total / (2 * np.pi)  # two-sided integral over w
        assert rms[name] == pytest.approx(np.sqrt(variance), rel=1e-6)


def test_rms_of_unstable_loop_raises():
    unstable = CAR.closed_loop([0.0, -3000.0, 0.0, 0.0])  # negative skyhook damping
    assert not unstable.is_stable
    with pytest.raises(UnstableSystemError, match="not asymptotically stable"):
        white_noise_rms(unstable)


def test_rms_with_feedthrough_raises():
    system = LinearSystem([[-1.0]], [[1.0]], [[1.0]], [[1.0]])
    with pytest.raises(ValueError, match="infinite"):
        white_noise_rms(system)


def test_lyapunov_checks():
    with pytest.raises(ValueError, match="not stable"):
        solve_lyapunov(np.eye(2), np.eye(2))
    with pytest.raises(ValueError, match="symmetric"):
        solve_lyapunov(-np.eye(2), [[1.0, 2.0], [0.0, 1.0]])
    # a nearly singular equation raises rather than return a perturbed solution
    A = np.array([[-1e-12, 1e8], [0.0, -1e-12]])
    with pytest.raises(LyapunovError, match="nearly singular"):
        solve_lyapunov(A, np.eye(2))
    # and an impossible residual demand is reported, not ignored
    with pytest.raises(LyapunovError, match="residual"):
        solve_lyapunov(CAR.A, np.diag([1.0, 2.0, 3.0, 4.0]), rtol=1e-30)


def test_linear_system_validation():
    with pytest.raises(ValueError, match="A must be square"):
        LinearSystem(np.ones((2, 3)), np.ones((2, 1)), np.ones((1, 2)), np.zeros((1, 1)))
    with pytest.raises(ValueError, match="C must have shape"):
        LinearSystem(np.eye(2), np.ones((2, 1)), np.ones((1, 3)), np.zeros((1, 1)))
    with pytest.raises(ValueError, match="unknown output"):
        CAR.closed_loop().output("power")


def test_state_feedback_requires_a_plant():
    with pytest.raises(TypeError, match="plant must have"):
        state_feedback(object(), None)


# ---------------------------------------------------------------- the plant contract: F is honoured
def _independent_closed_loop_response(plant, G, frequency_hz):
    """python-control: the plant with inputs [u; w], closed by the static law u = -G x (built by hand)."""
    import control

    A, B, L, C, D, F = plant.A, plant.B, plant.L, plant.C, plant.D, plant.F
    n, m = B.shape
    # outputs [y; x] so that the state can be fed back
    P = control.ss(A, np.hstack([B, L]), np.vstack([C, np.eye(n)]),
                   np.block([[D, F], [np.zeros((n, m)), np.zeros((n, L.shape[1]))]]))
    s = 2j * np.pi * frequency_hz
    Hp = P(s)  # (p + n, m + r)
    p = C.shape[0]
    Hyu, Hyw, Hxu, Hxw = Hp[:p, :m], Hp[:p, m:], Hp[p:, :m], Hp[p:, m:]
    # u = -G x, x = Hxu u + Hxw w  ->  u = -(I + G Hxu)^-1 G Hxw w
    U = -np.linalg.solve(np.eye(m) + G @ Hxu, G @ Hxw)
    return Hyw + Hyu @ U


def test_full_car_tire_deflection_keeps_the_road_feedthrough():
    from suspension_lib import FullCar

    car = FullCar.thesis()
    passive = frequency_response(state_feedback(car, None), [1.0])[:, :, 0]
    independent = _independent_closed_loop_response(car, np.zeros((4, 14)), 1.0)
    np.testing.assert_allclose(passive, independent, rtol=1e-9, atol=1e-12)
    # the number: zt1 per unit zr1 at 1 Hz has real part 0.055 (1.055 when F was dropped)
    zt1 = car.output_names.index("zt1")
    assert abs(passive[zt1, 0].real - 0.0554) < 5e-4


def test_full_car_state_feedback_with_a_gain_matches_python_control():
    from suspension_lib import FullCar
    from suspension_lib.design.lqr import output_weighted_lqr

    car = FullCar.thesis()
    G = output_weighted_lqr(car, 1e-4).gain
    ours = frequency_response(state_feedback(car, G), [1.0])[:, :, 0]
    np.testing.assert_allclose(ours, _independent_closed_loop_response(car, G, 1.0), rtol=1e-8, atol=1e-12)
    np.testing.assert_array_equal(state_feedback(car, G).D, car.F)


def test_open_loop_carries_f_and_a_plant_without_f_gets_zero():
    from types import SimpleNamespace

    from suspension_lib import FullCar, open_loop

    car = FullCar.thesis()
    np.testing.assert_array_equal(open_loop(car).D, car.F)
    q = QuarterCar()
    bare = SimpleNamespace(A=q.A, B=q.B, L=q.L, C=q.C, D=q.D)
    np.testing.assert_array_equal(open_loop(bare).D, np.zeros((3, 1)))


def test_compensator_feedback_honours_f_and_measurement_feedthrough():
    from types import SimpleNamespace

    from suspension_lib import compensator_feedback

    q = QuarterCar()
    F = np.array([[0.5], [0.0], [-1.0]])
    plant = SimpleNamespace(A=q.A, B=q.B, L=q.L, C=q.C, D=q.D, F=F)
    # a static compensator k measuring y_m = x1 + 0.3 w: u = -k (x1 + 0.3 w)
    k = 2000.0
    comp = LinearSystem(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), [[k]])
    loop = compensator_feedback(plant, comp, [[1.0, 0, 0, 0]], measurement_feedthrough=[[0.3]], include_control=True)
    G = np.array([[k, 0, 0, 0]])
    np.testing.assert_allclose(loop.A, q.A - q.B @ G)
    np.testing.assert_allclose(loop.B, q.L - q.B * k * 0.3)
    np.testing.assert_allclose(loop.D[:3], F - q.D * k * 0.3)
    np.testing.assert_allclose(loop.D[3], [-k * 0.3])


def test_quarter_car_has_a_zero_f():
    car = QuarterCar()
    assert car.F.shape == (3, 1) and not np.any(car.F)


def test_compensated_loop_with_the_design_alone_equals_the_old_call():
    from suspension_lib.design.lqg import lqg

    car = QuarterCar()
    for measured in ("sd", "vs"):
        design = lqg(car, measured, 1e-5, 1e-6)
        new = car.compensated_loop(design, include_control=True)
        old = car.compensated_loop(design.compensator, measured, include_control=True)
        np.testing.assert_array_equal(new.A, old.A)
        np.testing.assert_array_equal(new.C, old.C)
        assert design.measured_state == measured


def test_closed_loop_returns_the_contract_matrices():
    car = QuarterCar()
    G = np.array([[100.0, 1000.0, -50.0, 20.0]])
    loop = car.closed_loop(G)
    np.testing.assert_allclose(loop.A, car.A - car.B @ G)
    np.testing.assert_allclose(loop.B, car.L)
    np.testing.assert_allclose(loop.C, car.C - car.D @ G)
    np.testing.assert_allclose(loop.D, car.F)
