"""The thesis' printed numbers and statements, with their sources (data only).

C. Yue, *Control Law Designs for Active Suspensions in Automotive Vehicles*,
S.M. thesis, Massachusetts Institute of Technology, February 1988.

Every entry carries the number *as printed* (a string, so that the precision
the thesis gives is kept), its unit and its source: section, figure or
equation, and the thesis page number (the page numbers printed at the foot of
each page of the thesis). Nothing in this module is computed: the code that
reproduces a value lives elsewhere and compares itself against these entries
through :mod:`suspension_lib.checks`.

This module imports nothing from the rest of the package.
"""

from __future__ import annotations

from dataclasses import dataclass
from decimal import Decimal


@dataclass(frozen=True)
class ThesisValue:
    """One number printed in the thesis.

    Attributes
    ----------
    key : str
        Dotted identifier, e.g. ``"quarter_car.sprung_mode_frequency_hz"``.
    printed : str
        The number exactly as printed (``"1.25"``, ``"11"``, ``"66.67"``).
    unit : str
        SI unit of the number (``""`` for dimensionless).
    source : str
        Where it is printed: section, equation or figure, and page.
    description : str
        What the number is, in words.
    """

    key: str
    printed: str
    unit: str
    source: str
    description: str

    @property
    def value(self) -> float:
        """The printed number as a float."""
        return float(self.printed)

    @property
    def rounding_tolerance(self) -> float:
        """Half a unit of the last printed digit: what rounding alone can explain.

        ``"1.25"`` gives 0.005, ``"11"`` gives 0.5, ``"1.6e5"`` gives 0.05e5.
        """
        exponent = Decimal(self.printed).as_tuple().exponent
        return 0.5 * 10.0 ** exponent


@dataclass(frozen=True)
class ThesisClaim:
    """A qualitative statement of the thesis that the book tests.

    Attributes
    ----------
    key : str
        Dotted identifier.
    statement : str
        The statement, quoted or closely paraphrased from the thesis.
    source : str
        Section and page.
    """

    key: str
    statement: str
    source: str


def _values(*entries: ThesisValue) -> dict[str, ThesisValue]:
    table = {}
    for entry in entries:
        if entry.key in table:
            raise RuntimeError(f"duplicate thesis key {entry.key!r}")
        table[entry.key] = entry
    return table


#: Quarter-car parameters of fig. 2.1 (p. 21), taken by the thesis from Chalasani [2].
QUARTER_CAR_PARAMETERS = {
    "sprung_mass": ThesisValue("quarter_car.sprung_mass", "240", "kg", "fig. 2.1, p. 21", "sprung mass m_s"),
    "unsprung_mass": ThesisValue("quarter_car.unsprung_mass", "36", "kg", "fig. 2.1, p. 21", "unsprung mass m_u"),
    "suspension_damping": ThesisValue(
        "quarter_car.suspension_damping", "980", "N s/m", "fig. 2.1, p. 21", "suspension damping b_s"
    ),
    "suspension_stiffness": ThesisValue(
        "quarter_car.suspension_stiffness", "16000", "N/m", "fig. 2.1, p. 21", "suspension stiffness k_s"
    ),
    "tire_stiffness": ThesisValue(
        "quarter_car.tire_stiffness", "160000", "N/m", "fig. 2.1, p. 21", "tire stiffness k_t"
    ),
}

#: Full-car parameters of fig. 3.2 (p. 76), after Chalasani [16]; SI units.
FULL_CAR_PARAMETERS = {
    "sprung_mass": ThesisValue("full_car.sprung_mass", "1460", "kg", "fig. 3.2, p. 76", "sprung mass ms"),
    "roll_inertia": ThesisValue("full_car.roll_inertia", "460", "kg m^2", "fig. 3.2, p. 76", "roll moment of inertia Ix"),
    "pitch_inertia": ThesisValue("full_car.pitch_inertia", "2460", "kg m^2", "fig. 3.2, p. 76", "pitch moment of inertia Iy"),
    "front_unsprung_mass": ThesisValue("full_car.front_unsprung_mass", "40", "kg", "fig. 3.2, p. 76", "each front unsprung mass mf"),
    "rear_unsprung_mass": ThesisValue("full_car.rear_unsprung_mass", "35.5", "kg", "fig. 3.2, p. 76", "each rear unsprung mass mr"),
    "front_damping": ThesisValue("full_car.front_damping", "1290", "N s/m", "fig. 3.2, p. 76", "front suspension damping bf"),
    "rear_damping": ThesisValue("full_car.rear_damping", "1620", "N s/m", "fig. 3.2, p. 76", "rear suspension damping br"),
    "front_stiffness": ThesisValue("full_car.front_stiffness", "19960", "N/m", "fig. 3.2, p. 76", "front suspension stiffness kf"),
    "rear_stiffness": ThesisValue("full_car.rear_stiffness", "17500", "N/m", "fig. 3.2, p. 76", "rear suspension stiffness kr"),
    "front_antiroll_stiffness": ThesisValue("full_car.front_antiroll_stiffness", "19200", "N m/rad", "fig. 3.2, p. 76",
                                            "front anti-roll stiffness kRf"),
    "rear_antiroll_stiffness": ThesisValue("full_car.rear_antiroll_stiffness", "0.0", "N m/rad", "fig. 3.2, p. 76",
                                           "rear anti-roll stiffness kRr"),
    "front_tire_stiffness": ThesisValue("full_car.front_tire_stiffness", "175500", "N/m", "fig. 3.2, p. 76", "front tire stiffness kTf"),
    "rear_tire_stiffness": ThesisValue("full_car.rear_tire_stiffness", "175500", "N/m", "fig. 3.2, p. 76", "rear tire stiffness kTr"),
    "front_track": ThesisValue("full_car.front_track", "1.522", "m", "fig. 3.2, p. 76", "front track width tf"),
    "rear_track": ThesisValue("full_car.rear_track", "1.51", "m", "fig. 3.2, p. 76", "rear track width tr"),
    "front_axle_distance": ThesisValue("full_car.front_axle_distance", "1.011", "m", "fig. 3.2, p. 76",
                                       "distance from the front axle to the c.g. a"),
    "rear_axle_distance": ThesisValue("full_car.rear_axle_distance", "1.803", "m", "fig. 3.2, p. 76",
                                      "distance from the rear axle to the c.g. b"),
    "driver_x": ThesisValue("full_car.driver_x", "-0.32", "m", "fig. 3.2, p. 76", "longitudinal position of the driver from the c.g."),
    "driver_y": ThesisValue("full_car.driver_y", "-0.38", "m", "fig. 3.2, p. 76", "lateral position of the driver from the c.g."),
}

#: Rill's road parameters (sec. 3.2.1, p. 82).
ROAD_PARAMETERS = {
    "roughness": ThesisValue("road.roughness", "1.52e-5", "m", "sec. 3.2.1, p. 80", "road roughness S0"),
    "alpha": ThesisValue("road.alpha", "0.75", "", "sec. 3.2.1, p. 80", "ratio alpha of out-of-phase to in-phase content"),
    "beta1": ThesisValue("road.beta1", "0.3", "1/m", "sec. 3.2.1, p. 80", "in-phase filter break beta1"),
    "beta2": ThesisValue("road.beta2", "1.5", "1/m", "sec. 3.2.1, p. 80", "out-of-phase filter break beta2"),
    "g1": ThesisValue("road.g1", "1.0", "", "sec. 3.2.1, p. 80", "in-phase filter gain g1"),
}


VALUES: dict[str, ThesisValue] = _values(
    *QUARTER_CAR_PARAMETERS.values(),
    *FULL_CAR_PARAMETERS.values(),
    *ROAD_PARAMETERS.values(),
    ThesisValue("road.g2", "1.138", "", "sec. 3.2.1, eq. 3.25, p. 80", "out-of-phase filter gain g2 = 2 sqrt(alpha)/tf"),
    # Fig. 3.3 (p. 77): eigenvalues of the passive full car.
    ThesisValue("full_car.eig_body_heave_pitch_1_real", "-1.16", "rad/s", "fig. 3.3, p. 77", "real part of the body heave pitch 1 mode"),
    ThesisValue("full_car.eig_body_heave_pitch_1_imag", "6.21", "rad/s", "fig. 3.3, p. 77", "imaginary part of the body heave pitch 1 mode"),
    ThesisValue("full_car.eig_body_heave_pitch_2_real", "-2.80", "rad/s", "fig. 3.3, p. 77", "real part of the body heave pitch 2 mode"),
    ThesisValue("full_car.eig_body_heave_pitch_2_imag", "7.70", "rad/s", "fig. 3.3, p. 77", "imaginary part of the body heave pitch 2 mode"),
    ThesisValue("full_car.eig_body_roll_real", "-2.83", "rad/s", "fig. 3.3, p. 77", "real part of the body roll mode"),
    ThesisValue("full_car.eig_body_roll_imag", "10.45", "rad/s", "fig. 3.3, p. 77", "imaginary part of the body roll mode"),
    ThesisValue("full_car.eig_suspension_heave_pitch_1_real", "-16.39", "rad/s", "fig. 3.3, p. 77", "real part of the suspension heave pitch 1 mode"),
    ThesisValue("full_car.eig_suspension_heave_pitch_1_imag", "67.42", "rad/s", "fig. 3.3, p. 77", "imaginary part of the suspension heave pitch 1 mode"),
    ThesisValue("full_car.eig_suspension_heave_pitch_2_real", "-23.27", "rad/s", "fig. 3.3, p. 77", "real part of the suspension heave pitch 2 mode"),
    ThesisValue("full_car.eig_suspension_heave_pitch_2_imag", "68.10", "rad/s", "fig. 3.3, p. 77", "imaginary part of the suspension heave pitch 2 mode"),
    ThesisValue("full_car.eig_suspension_roll_warp_1_real", "-16.65", "rad/s", "fig. 3.3, p. 77", "real part of the suspension roll warp 1 mode"),
    ThesisValue("full_car.eig_suspension_roll_warp_1_imag", "70.14", "rad/s", "fig. 3.3, p. 77", "imaginary part of the suspension roll warp 1 mode"),
    ThesisValue("full_car.eig_suspension_roll_warp_2_real", "-21.19", "rad/s", "fig. 3.3, p. 77", "real part of the suspension roll warp 2 mode"),
    ThesisValue("full_car.eig_suspension_roll_warp_2_imag", "70.81", "rad/s", "fig. 3.3, p. 77", "imaginary part of the suspension roll warp 2 mode"),
    ThesisValue("full_car.wn_body_heave_pitch_1", "6.31", "rad/s", "fig. 3.3, p. 77", "natural frequency of the body heave pitch 1 mode"),
    ThesisValue("full_car.zeta_body_heave_pitch_1", "0.18", "", "fig. 3.3, p. 77", "damping ratio of the body heave pitch 1 mode"),
    ThesisValue("full_car.wn_body_heave_pitch_2", "8.20", "rad/s", "fig. 3.3, p. 77", "natural frequency of the body heave pitch 2 mode"),
    ThesisValue("full_car.zeta_body_heave_pitch_2", "0.34", "", "fig. 3.3, p. 77", "damping ratio of the body heave pitch 2 mode"),
    ThesisValue("full_car.wn_body_roll", "10.83", "rad/s", "fig. 3.3, p. 77", "natural frequency of the body roll mode"),
    ThesisValue("full_car.zeta_body_roll", "0.26", "", "fig. 3.3, p. 77", "damping ratio of the body roll mode"),
    # Fig. 3.6 (p. 85): rms outputs of the passive car at 80 km/h (ad in m/s^2, the others in cm).
    ThesisValue("full_car.rms80_ad", "0.99", "m/s^2", "fig. 3.6, p. 85", "rms acceleration at the driver's seat, passive, 80 km/h"),
    ThesisValue("full_car.rms80_zs1", "1.17", "cm", "fig. 3.6, p. 85", "rms left-front suspension deflection, passive, 80 km/h"),
    ThesisValue("full_car.rms80_zs2", "1.17", "cm", "fig. 3.6, p. 85", "rms right-front suspension deflection, passive, 80 km/h"),
    ThesisValue("full_car.rms80_zs3", "0.92", "cm", "fig. 3.6, p. 85", "rms right-rear suspension deflection, passive, 80 km/h"),
    ThesisValue("full_car.rms80_zs4", "0.92", "cm", "fig. 3.6, p. 85", "rms left-rear suspension deflection, passive, 80 km/h"),
    ThesisValue("full_car.rms80_zsav", "0.87", "cm", "fig. 3.6, p. 85", "rms average suspension deflection, passive, 80 km/h"),
    ThesisValue("full_car.rms80_zt1", "0.49", "cm", "fig. 3.6, p. 85", "rms left-front tire deflection, passive, 80 km/h"),
    ThesisValue("full_car.rms80_zt2", "0.49", "cm", "fig. 3.6, p. 85", "rms right-front tire deflection, passive, 80 km/h"),
    ThesisValue("full_car.rms80_zt3", "0.46", "cm", "fig. 3.6, p. 85", "rms right-rear tire deflection, passive, 80 km/h"),
    ThesisValue("full_car.rms80_zt4", "0.46", "cm", "fig. 3.6, p. 85", "rms left-rear tire deflection, passive, 80 km/h"),
    ThesisValue("full_car.rms80_ztav", "0.31", "cm", "fig. 3.6, p. 85", "rms average tire deflection, passive, 80 km/h"),
    # Section 4.2, the full-car LQR (pp. 108-118).
    ThesisValue("lqr4.fig_4_12_power_saturation_hp", "0.216", "hp", "sec. 4.2.2, p. 111", "power at which the driver's acceleration reaches zero (p1 -> 5e6)"),
    ThesisValue("lqr4.fig_4_12_zsav_min_percent", "60", "%", "sec. 4.2.2, p. 111", "minimum of zsav along the p1 sweep, percent of passive"),
    ThesisValue("lqr4.fig_4_12_ztav_limit_percent", "91", "%", "sec. 4.2.2, p. 111", "limit of ztav along the p1 sweep, percent of passive"),
    ThesisValue("lqr4.fig_4_13_cg_min_percent", "46", "%", "sec. 4.2.2, fig. 4.13, p. 111", "minimum c.g. vertical acceleration along the p1 sweep"),
    ThesisValue("lqr4.fig_4_14_ad", "46", "%", "fig. 4.14, p. 114", "ad, LQR p = (140, 400, 4e4, 1e-3), percent of passive"),
    ThesisValue("lqr4.fig_4_14_zs1", "80", "%", "fig. 4.14, p. 114", "zs1, LQR p = (140, 400, 4e4, 1e-3), percent of passive"),
    ThesisValue("lqr4.fig_4_14_zs2", "88", "%", "fig. 4.14, p. 114", "zs2, LQR p = (140, 400, 4e4, 1e-3), percent of passive"),
    ThesisValue("lqr4.fig_4_14_zs3", "86", "%", "fig. 4.14, p. 114", "zs3, LQR p = (140, 400, 4e4, 1e-3), percent of passive"),
    ThesisValue("lqr4.fig_4_14_zs4", "103", "%", "fig. 4.14, p. 114", "zs4, LQR p = (140, 400, 4e4, 1e-3), percent of passive"),
    ThesisValue("lqr4.fig_4_14_zsav", "76", "%", "fig. 4.14, p. 114", "zsav, LQR p = (140, 400, 4e4, 1e-3), percent of passive"),
    ThesisValue("lqr4.fig_4_14_zt1", "96", "%", "fig. 4.14, p. 114", "zt1, LQR p = (140, 400, 4e4, 1e-3), percent of passive"),
    ThesisValue("lqr4.fig_4_14_zt2", "100", "%", "fig. 4.14, p. 114", "zt2, LQR p = (140, 400, 4e4, 1e-3), percent of passive"),
    ThesisValue("lqr4.fig_4_14_zt3", "100", "%", "fig. 4.14, p. 114", "zt3, LQR p = (140, 400, 4e4, 1e-3), percent of passive"),
    ThesisValue("lqr4.fig_4_14_zt4", "100", "%", "fig. 4.14, p. 114", "zt4, LQR p = (140, 400, 4e4, 1e-3), percent of passive"),
    ThesisValue("lqr4.fig_4_14_ztav", "94", "%", "fig. 4.14, p. 114", "ztav, LQR p = (140, 400, 4e4, 1e-3), percent of passive"),
    ThesisValue("lqr4.fig_4_14_power_hp", "0.12", "hp", "fig. 4.14, p. 114", "power, LQR p = (140, 400, 4e4, 1e-3)"),
    ThesisValue("lqr4.fig_4_15_zsav_min_percent", "57", "%", "sec. 4.2.3, p. 115", "minimum of zsav along the p2 sweep (point A)"),
    ThesisValue("lqr4.fig_4_15_power_at_min_hp", "0.13", "hp", "sec. 4.2.3, p. 115", "power at point A"),
    ThesisValue("lqr4.fig_4_15_ztav_limit_percent", "93", "%", "sec. 4.2.3, p. 115", "limit of ztav along the p2 sweep"),
    ThesisValue("lqr4.fig_4_16_ad", "80", "%", "fig. 4.16, p. 117", "ad, LQR at point A p = (5e-4, 5e7, 1.6e5, 0.01), percent of passive"),
    ThesisValue("lqr4.fig_4_16_zs1", "71", "%", "fig. 4.16, p. 117", "zs1, LQR at point A p = (5e-4, 5e7, 1.6e5, 0.01), percent of passive"),
    ThesisValue("lqr4.fig_4_16_zs2", "71", "%", "fig. 4.16, p. 117", "zs2, LQR at point A p = (5e-4, 5e7, 1.6e5, 0.01), percent of passive"),
    ThesisValue("lqr4.fig_4_16_zs3", "88", "%", "fig. 4.16, p. 117", "zs3, LQR at point A p = (5e-4, 5e7, 1.6e5, 0.01), percent of passive"),
    ThesisValue("lqr4.fig_4_16_zs4", "88", "%", "fig. 4.16, p. 117", "zs4, LQR at point A p = (5e-4, 5e7, 1.6e5, 0.01), percent of passive"),
    ThesisValue("lqr4.fig_4_16_zsav", "57", "%", "fig. 4.16, p. 117", "zsav, LQR at point A p = (5e-4, 5e7, 1.6e5, 0.01), percent of passive"),
    ThesisValue("lqr4.fig_4_16_zt1", "96", "%", "fig. 4.16, p. 117", "zt1, LQR at point A p = (5e-4, 5e7, 1.6e5, 0.01), percent of passive"),
    ThesisValue("lqr4.fig_4_16_zt2", "96", "%", "fig. 4.16, p. 117", "zt2, LQR at point A p = (5e-4, 5e7, 1.6e5, 0.01), percent of passive"),
    ThesisValue("lqr4.fig_4_16_zt3", "102", "%", "fig. 4.16, p. 117", "zt3, LQR at point A p = (5e-4, 5e7, 1.6e5, 0.01), percent of passive"),
    ThesisValue("lqr4.fig_4_16_zt4", "102", "%", "fig. 4.16, p. 117", "zt4, LQR at point A p = (5e-4, 5e7, 1.6e5, 0.01), percent of passive"),
    ThesisValue("lqr4.fig_4_16_ztav", "94", "%", "fig. 4.16, p. 117", "ztav, LQR at point A p = (5e-4, 5e7, 1.6e5, 0.01), percent of passive"),
    ThesisValue("lqr4.fig_4_16_power_hp", "0.13", "hp", "fig. 4.16, p. 117", "power at point A"),
    ThesisValue("lqr4.fig_4_16_mode1_wn", "6.92", "rad/s", "fig. 4.16, p. 117", "natural frequency of mode 1 (fig. 4.16 order) at point A"),
    ThesisValue("lqr4.fig_4_16_mode1_zeta", "0.27", "", "fig. 4.16, p. 117", "damping ratio of mode 1 at point A"),
    ThesisValue("lqr4.fig_4_16_mode2_wn", "10.79", "rad/s", "fig. 4.16, p. 117", "natural frequency of mode 2 (fig. 4.16 order) at point A"),
    ThesisValue("lqr4.fig_4_16_mode2_zeta", "0.63", "", "fig. 4.16, p. 117", "damping ratio of mode 2 at point A"),
    ThesisValue("lqr4.fig_4_16_mode3_wn", "10.45", "rad/s", "fig. 4.16, p. 117", "natural frequency of mode 3 (fig. 4.16 order) at point A"),
    ThesisValue("lqr4.fig_4_16_mode3_zeta", "0.26", "", "fig. 4.16, p. 117", "damping ratio of mode 3 at point A"),
    ThesisValue("lqr4.fig_4_16_mode4_wn", "69.63", "rad/s", "fig. 4.16, p. 117", "natural frequency of mode 4 (fig. 4.16 order) at point A"),
    ThesisValue("lqr4.fig_4_16_mode4_zeta", "0.24", "", "fig. 4.16, p. 117", "damping ratio of mode 4 at point A"),
    ThesisValue("lqr4.fig_4_16_mode5_wn", "72.80", "rad/s", "fig. 4.16, p. 117", "natural frequency of mode 5 (fig. 4.16 order) at point A"),
    ThesisValue("lqr4.fig_4_16_mode5_zeta", "0.33", "", "fig. 4.16, p. 117", "damping ratio of mode 5 at point A"),
    ThesisValue("lqr4.fig_4_16_mode6_wn", "72.09", "rad/s", "fig. 4.16, p. 117", "natural frequency of mode 6 (fig. 4.16 order) at point A"),
    ThesisValue("lqr4.fig_4_16_mode6_zeta", "0.23", "", "fig. 4.16, p. 117", "damping ratio of mode 6 at point A"),
    ThesisValue("lqr4.fig_4_16_mode7_wn", "73.91", "rad/s", "fig. 4.16, p. 117", "natural frequency of mode 7 (fig. 4.16 order) at point A"),
    ThesisValue("lqr4.fig_4_16_mode7_zeta", "0.29", "", "fig. 4.16, p. 117", "damping ratio of mode 7 at point A"),
    ThesisValue("lqr4.fig_4_16_gain_r1_c1", "-0.734", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 1, column 1 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r1_c2", "0.206", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 1, column 2 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r1_c3", "0.000", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 1, column 3 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r1_c4", "-0.513", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 1, column 4 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r1_c5", "-0.494", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 1, column 5 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r1_c6", "0.000", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 1, column 6 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r1_c7", "0.000", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 1, column 7 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r1_c8", "-0.248", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 1, column 8 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r1_c9", "-0.028", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 1, column 9 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r1_c10", "0.000", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 1, column 10 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r1_c11", "0.010", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 1, column 11 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r1_c12", "0.003", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 1, column 12 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r1_c13", "0.000", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 1, column 13 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r1_c14", "0.000", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 1, column 14 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r3_c1", "-1.760", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 3, column 1 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r3_c2", "0.115", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 3, column 2 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r3_c3", "0.000", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 3, column 3 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r3_c4", "-0.600", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 3, column 4 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r3_c5", "-0.805", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 3, column 5 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r3_c6", "0.000", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 3, column 6 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r3_c7", "0.000", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 3, column 7 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r3_c8", "-0.329", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 3, column 8 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r3_c9", "-0.079", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 3, column 9 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r3_c10", "0.000", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 3, column 10 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r3_c11", "0.014", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 3, column 11 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r3_c12", "0.005", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 3, column 12 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r3_c13", "0.000", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 3, column 13 (x 1e4)"),
    ThesisValue("lqr4.fig_4_16_gain_r3_c14", "0.000", "1e4", "fig. 4.16, p. 117", "gain matrix at point A, row 3, column 14 (x 1e4)"),
    ThesisValue("lqr4.best_ztav_cm", "0.28", "cm", "sec. 4.2.4, p. 118", "lowest average tire deflection found by varying the penalties"),
    ThesisValue("lqr4.best_ztav_power_hp", "0.19", "hp", "sec. 4.2.4, p. 118", "power of that design"),
    # Section 4.1, decoupling and pole placement (pp. 88-107).
    ThesisValue("placement.decoupled_susp_real", "-18.86", "rad/s", "sec. 4.1.3, p. 94", "real part of the decoupled suspension-heave poles"),
    ThesisValue("placement.decoupled_susp_imag", "67.87", "rad/s", "sec. 4.1.3, p. 94", "imaginary part of the decoupled suspension-heave poles"),
    ThesisValue("placement.decoupled_body_real", "-1.66", "rad/s", "sec. 4.1.3, p. 94", "real part of the decoupled body-heave poles"),
    ThesisValue("placement.decoupled_body_imag", "6.68", "rad/s", "sec. 4.1.3, p. 94", "imaginary part of the decoupled body-heave poles"),
    ThesisValue("placement.body_wn", "6.88", "rad/s", "sec. 4.1.3, p. 94", "natural frequency of the decoupled body-heave mode"),
    ThesisValue("placement.body_zeta", "0.24", "", "sec. 4.1.3, p. 94", "damping ratio of the decoupled body-heave mode"),
    ThesisValue("placement.susp_wn", "70", "rad/s", "sec. 4.1.3, p. 100", "natural frequency of the decoupled suspension-heave mode"),
    ThesisValue("placement.susp_zeta", "0.28", "", "sec. 4.1.3, p. 100", "damping ratio of the decoupled suspension-heave mode"),
    ThesisValue("placement.lowest_power_hp", "1", "hp", "sec. 4.1.3, p. 100", "lowest power of the suspension sweep (at 80 rad/s, zeta 0.3)"),
    ThesisValue("placement.body_12_ad_percent", "73", "%", "sec. 4.1.3, p. 100", "ad at body mode 12 rad/s, zeta 1 (body sweep)"),
    ThesisValue("placement.body_12_power_hp", "0.24", "hp", "sec. 4.1.3, p. 105", "power at body mode 12 rad/s, zeta 1 (body sweep)"),
    ThesisValue("placement.fig_4_11_60_ad", "47", "%", "fig. 4.11a, p. 107", "ad, suspension 60 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_60_zs_front", "68", "%", "fig. 4.11a, p. 107", "front suspension deflection, suspension 60 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_60_zs_rear", "133", "%", "fig. 4.11a, p. 107", "rear suspension deflection, suspension 60 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_60_zt_front", "109", "%", "fig. 4.11a, p. 107", "front tire deflection, suspension 60 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_60_zt_rear", "129", "%", "fig. 4.11a, p. 107", "rear tire deflection, suspension 60 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_60_power", "0.87", "hp", "fig. 4.11a, p. 107", "power, suspension 60 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_70_ad", "49", "%", "fig. 4.11a, p. 107", "ad, suspension 70 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_70_zs_front", "55", "%", "fig. 4.11a, p. 107", "front suspension deflection, suspension 70 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_70_zs_rear", "117", "%", "fig. 4.11a, p. 107", "rear suspension deflection, suspension 70 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_70_zt_front", "94", "%", "fig. 4.11a, p. 107", "front tire deflection, suspension 70 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_70_zt_rear", "113", "%", "fig. 4.11a, p. 107", "rear tire deflection, suspension 70 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_70_power", "0.56", "hp", "fig. 4.11a, p. 107", "power, suspension 70 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_100_ad", "55", "%", "fig. 4.11a, p. 107", "ad, suspension 100 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_100_zs_front", "43", "%", "fig. 4.11a, p. 107", "front suspension deflection, suspension 100 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_100_zs_rear", "98", "%", "fig. 4.11a, p. 107", "rear suspension deflection, suspension 100 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_100_zt_front", "102", "%", "fig. 4.11a, p. 107", "front tire deflection, suspension 100 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_100_zt_rear", "121", "%", "fig. 4.11a, p. 107", "rear tire deflection, suspension 100 rad/s zeta 1, body 10 rad/s zeta 1"),
    ThesisValue("placement.fig_4_11_100_power", "0.61", "hp", "fig. 4.11a, p. 107", "power, suspension 100 rad/s zeta 1, body 10 rad/s zeta 1"),
    # Section 2.2, the passive suspension (p. 23).
    ThesisValue("quarter_car.sprung_mode_frequency_hz", "1.25", "Hz", "sec. 2.2, p. 23",
                "natural frequency of the sprung-mass mode"),
    ThesisValue("quarter_car.sprung_mode_damping", "0.22", "", "sec. 2.2, p. 23",
                "damping ratio of the sprung-mass mode"),
    ThesisValue("quarter_car.wheel_hop_frequency_hz", "11", "Hz", "sec. 2.2, p. 23",
                "natural frequency of the unsprung-mass (wheel-hop) mode"),
    ThesisValue("quarter_car.wheel_hop_damping", "0.2", "", "sec. 2.2, p. 23",
                "damping ratio of the wheel-hop mode"),
    ThesisValue("quarter_car.zero_u_to_as_imag", "66.67", "rad/s", "eq. 2.7, p. 23",
                "imaginary zeros +-j sqrt(kt/mu) of the transfer function u -> as"),
    ThesisValue("quarter_car.zero_u_to_sd_imag", "24", "rad/s", "eq. 2.8, p. 23",
                "imaginary zeros +-j sqrt(kt/(ms+mu)) of the transfer function u -> sd"),
    # Asymptote slopes of the passive transfer functions (pp. 24, 27).
    ThesisValue("quarter_car.slope_as_low", "20", "dB/dec", "sec. 2.2, p. 24",
                "low-frequency slope of H_as (road velocity -> body acceleration)"),
    ThesisValue("quarter_car.slope_as_high", "-40", "dB/dec", "sec. 2.2, p. 24",
                "high-frequency slope of H_as"),
    ThesisValue("quarter_car.slope_sd_low", "20", "dB/dec", "sec. 2.2, p. 24",
                "low-frequency slope of H_sd (road velocity -> suspension deflection)"),
    ThesisValue("quarter_car.slope_sd_high", "-60", "dB/dec", "sec. 2.2, p. 24",
                "high-frequency slope of H_sd"),
    ThesisValue("quarter_car.slope_td_low", "20", "dB/dec", "sec. 2.2, p. 27",
                "low-frequency slope of H_td (road velocity -> tire deflection)"),
    ThesisValue("quarter_car.slope_td_high", "-20", "dB/dec", "sec. 2.2, p. 27",
                "high-frequency slope of H_td"),
    # Section 2.3, the invariant point (p. 30).
    ThesisValue("quarter_car.invariant_frequency_hz", "10.6", "Hz", "sec. 2.3, eq. 2.23, p. 30",
                "frequency sqrt(kt/mu)/(2 pi) of the invariant point of H_as"),
    ThesisValue("quarter_car.invariant_gain_db", "20", "dB", "sec. 2.3, p. 30",
                "gain of H_as at the invariant point, for every control law"),
    # Section 2.4.1, the LQR (pp. 33-38).
    ThesisValue("lqr.slope_as_high", "-20", "dB/dec", "sec. 2.4.1, eq. 2.35, p. 34",
                "high-frequency slope of H_as under the LQR (the zero from g3)"),
    ThesisValue("lqr.slope_as_low", "20", "dB/dec", "sec. 2.4.1, eq. 2.35, p. 34",
                "low-frequency slope of H_as under the LQR (unchanged)"),
    ThesisValue("lqr.invariant_gain_db", "20", "dB", "sec. 2.4.1, fig. 2.8, p. 34",
                "gain of H_as at 10.6 Hz under the LQR, for every p"),
    ThesisValue("lqr.slope_sd_low", "0", "dB/dec", "sec. 2.4.1, eq. 2.37, p. 36",
                "low-frequency slope of H_sd under the LQR (a constant gain)"),
    ThesisValue("lqr.slope_sd_high", "-60", "dB/dec", "sec. 2.4.1, eq. 2.38, p. 36",
                "high-frequency slope of H_sd under the LQR (as passive)"),
    ThesisValue("lqr.slope_td_low", "20", "dB/dec", "sec. 2.4.1, eq. 2.40, p. 36",
                "low-frequency slope of H_td under the LQR (as passive)"),
    ThesisValue("lqr.slope_td_high", "-20", "dB/dec", "sec. 2.4.1, eq. 2.41, p. 36",
                "high-frequency slope of H_td under the LQR (as passive)"),
    ThesisValue("lqr.slope_as_high_g3_zero", "-40", "dB/dec", "sec. 2.4.1, fig. 2.12, p. 38",
                "high-frequency slope of H_as with the LQR gain and g3 = 0"),
    # Section 2.4.2, sprung-mass velocity feedback (pp. 38-45).
    ThesisValue("velocity.slope_as_high", "-40", "dB/dec", "sec. 2.4.2, p. 42",
                "high-frequency slope of H_as under sprung-mass velocity feedback"),
    ThesisValue("velocity.invariant_gain_db", "20", "dB", "sec. 2.6, p. 57",
                "gain of H_as at 10.6 Hz under velocity feedback"),
    # Section 2.5, LQG (pp. 46-52) and the compensator printed in sec. 2.6 (p. 62).
    ThesisValue("lqg.slope_as_low", "20", "dB/dec", "sec. 2.5.1, eq. 2.52, p. 49",
                "low-frequency slope of H_as under any dynamic compensator"),
    ThesisValue("lqg.slope_as_high", "-40", "dB/dec", "sec. 2.5.1, eq. 2.52, p. 49",
                "high-frequency slope of H_as under any dynamic compensator"),
    ThesisValue("lqg.slope_sd_low_sd_feedback", "20", "dB/dec", "sec. 2.5.2, p. 50",
                "low-frequency slope of H_sd with the LQG measuring sd"),
    ThesisValue("lqg.slope_sd_low_velocity_feedback", "0", "dB/dec", "sec. 2.5.2, p. 50",
                "low-frequency slope of H_sd with the LQG measuring sprung velocity (constant gain)"),
    ThesisValue("lqg.K_num_s3", "-1.7e7", "", "sec. 2.6, p. 58", "K(s), sd measured, p = 1e-5, mu = 1e-6: numerator s^3"),
    ThesisValue("lqg.K_num_s2", "-1.7e9", "", "sec. 2.6, p. 58", "K(s) numerator s^2"),
    ThesisValue("lqg.K_num_s1", "-4.4e10", "", "sec. 2.6, p. 58", "K(s) numerator s^1"),
    ThesisValue("lqg.K_num_s0", "-2.3e11", "", "sec. 2.6, p. 58", "K(s) numerator s^0"),
    ThesisValue("lqg.K_den_s3", "302", "", "sec. 2.6, p. 58", "K(s) monic denominator s^3"),
    ThesisValue("lqg.K_den_s2", "5e5", "", "sec. 2.6, p. 58", "K(s) denominator s^2"),
    ThesisValue("lqg.K_den_s1", "4.3e6", "", "sec. 2.6, p. 58", "K(s) denominator s^1"),
    ThesisValue("lqg.K_den_s0", "-1.4e7", "", "sec. 2.6, p. 58", "K(s) denominator s^0"),
    # Section 2.7, semi-active power bands (p. 66), LQG measuring sd, p = 1e-4, mu = 1e-6 (fig. 2.26).
    ThesisValue("semi_active.lqg_band1_start_hz", "0.7", "Hz", "sec. 2.7, fig. 2.26, p. 60",
                "LQG (sd, p = 1e-4, mu = 1e-6): start of the first band with P > 0 (thesis' convention)"),
    ThesisValue("semi_active.lqg_band1_end_hz", "9", "Hz", "sec. 2.7, fig. 2.26, p. 60", "end of the first band with P > 0"),
    ThesisValue("semi_active.lqg_band2_start_hz", "12", "Hz", "sec. 2.7, fig. 2.26, p. 60", "start of the second band with P > 0"),
    ThesisValue("semi_active.lqg_band2_end_hz", "32", "Hz", "sec. 2.7, fig. 2.26, p. 60", "end of the second band with P > 0"),
)

CLAIMS: dict[str, ThesisClaim] = {
    claim.key: claim
    for claim in (
        ThesisClaim("quarter_car.two_modes",
                    "There are two natural modes of vibration, typically one at 1 Hz associated with the "
                    "sprung mass, and the second one at about 10 Hz associated with the unsprung mass.",
                    "sec. 1.2, p. 10"),
        ThesisClaim("quarter_car.damping_acceleration_tradeoff",
                    "High suspension damping improves the isolation of the sprung mass [at its resonance], "
                    "worsens it up to the second resonance peak, and beyond that the roll-off rate is "
                    "deteriorated (fig. 1.2a).",
                    "sec. 1.2, p. 10"),
        ThesisClaim("quarter_car.damping_tire_tradeoff",
                    "Low damping results in pronounced peaks [of tire deflection] at the two natural "
                    "frequencies but reduced tire deflection at the in-between frequencies (fig. 1.2b).",
                    "sec. 1.2, p. 10"),
        ThesisClaim("quarter_car.rms_damping_tradeoff",
                    "As damping is increased, both r.m.s. acceleration and r.m.s. suspension deflection are "
                    "decreased, until at a certain point the trend is reversed and the r.m.s. vertical "
                    "acceleration begins to increase (fig. 1.3).",
                    "sec. 1.2, p. 11"),
        ThesisClaim("quarter_car.rms_tire_tradeoff",
                    "As damping is increased, r.m.s. tire deflection decreases at first and then increases "
                    "again (fig. 1.3).",
                    "sec. 1.2, p. 11"),
        ThesisClaim("quarter_car.softer_spring_tradeoff",
                    "When the stiffness is decreased (stiffness ratio increased), the curve is shifted down, "
                    "indicating an improvement in vibration isolation. However, a soft suspension results "
                    "in large suspension stroke (fig. 1.3).",
                    "sec. 1.2, p. 11"),
        ThesisClaim("quarter_car.zeros_on_imaginary_axis",
                    "The transfer function from u to as has zeros at 0, 0, +-j sqrt(kt/mu); from u to td two "
                    "zeros at 0. All of the zeros lie on the imaginary axis (eqs. 2.7-2.9).",
                    "sec. 2.2, p. 23"),
        ThesisClaim("quarter_car.asymptotes_as",
                    "H_as(s) -> s as s -> 0 (eq. 2.11) and H_as(s) -> kt bs / (mu ms s^2) as s -> inf (eq. 2.12).",
                    "sec. 2.2, eqs. 2.11-2.12, p. 24"),
        ThesisClaim("quarter_car.asymptotes_sd",
                    "H_sd(s) -> -ms s / ks as s -> 0 (eq. 2.14) and H_sd(s) -> -kt / (mu s^3) as s -> inf "
                    "(eq. 2.15; signs as reconstructed, the OCR drops them).",
                    "sec. 2.2, eqs. 2.14-2.15, p. 24"),
        ThesisClaim("quarter_car.asymptotes_td",
                    "H_td(s) -> -(ms + mu) s / kt as s -> 0 (eq. 2.17) and H_td(s) -> -1/s as s -> inf "
                    "(eq. 2.18; signs as reconstructed).",
                    "sec. 2.2, eqs. 2.17-2.18, p. 27"),
        # Section 2.4.1, the LQR.
        ThesisClaim("lqr.characteristic_polynomial",
                    "The closed-loop characteristic polynomial is d(s) = mu ms s^4 + ((bs + g2) mu + (bs - g4) ms) s^3 "
                    "+ ((ks + g1) mu + (kt + ks + g1 - g3) ms) s^2 + (bs + g2) kt s + (ks + g1) kt (eq. 2.32).",
                    "sec. 2.4.1, p. 33"),
        ThesisClaim("lqr.root_locus",
                    "As p is decreased, the poles of the sprung mass mode move away from the imaginary axis and become "
                    "faster and more damped, whereas those of the wheel-hop mode move towards the imaginary axis and "
                    "become slower and less damped (fig. 2.7).",
                    "sec. 2.4.1, pp. 33-34"),
        ThesisClaim("lqr.isolation",
                    "Isolation is improved at the first peak but unchanged at the second peak ... Isolation is "
                    "deteriorated at high frequencies because of the additional zero (fig. 2.8).",
                    "sec. 2.4.1, p. 34"),
        ThesisClaim("lqr.asymptote_as_high",
                    "lim_{s->inf} H_as(s) = g3 / (ms s): the roll-off is -20 dB/dec, caused by the tire-deflection "
                    "gain g3 (eq. 2.35).",
                    "sec. 2.4.1, p. 34"),
        ThesisClaim("lqr.sd_low_frequency_gain",
                    "The low-frequency gain of H_sd stays constant at -(g2 + g4)/(ks + g1) (eq. 2.37): the "
                    "suspension deflection is amplified up to the sprung mass mode, more as more control is used "
                    "(fig. 2.9).",
                    "sec. 2.4.1, p. 36"),
        ThesisClaim("lqr.wheel_hop_amplification",
                    "Suspension and tire deflection peaks at the wheel-hop frequency are amplified as p is decreased "
                    "(figs. 2.9, 2.10); the first peak of tire deflection is reduced.",
                    "sec. 2.4.1, pp. 36-38"),
        ThesisClaim("lqr.no_amplification_p1e-4",
                    "Deterioration at the second peaks can be avoided if p is increased to 1e-4, in which case there "
                    "is almost no improvement at the first peaks (fig. 2.11).",
                    "sec. 2.4.1, p. 38"),
        ThesisClaim("lqr.g3_zero",
                    "With g3 forced to zero the roll-off at high frequencies remains at -40 dB/dec so that the "
                    "cross-over between active and passive designs disappears ... it is possible to improve body "
                    "isolation at all frequencies (fig. 2.12).",
                    "sec. 2.4.1, p. 38"),
        # Section 2.4.2, velocity feedback.
        ThesisClaim("velocity.root_locus",
                    "The poles of the wheel-hop mode move away from the imaginary axis very slowly ... They remain at "
                    "approximately the same locations at a feedback gain of 2000 (fig. 2.13).",
                    "sec. 2.4.2, pp. 38-42"),
        ThesisClaim("velocity.sd_low_frequency_gain",
                    "The low-frequency gain of suspension deflection is constant and, from eq. 2.37, lower than that "
                    "in the LQR for the same value of g2, since g4 is zero.",
                    "sec. 2.4.2, p. 42"),
        ThesisClaim("velocity.resonance_improvement",
                    "There is significant improvement in isolation and road-holding at the sprung mass resonance "
                    "frequency when the gain is increased (figs. 2.14-2.16).",
                    "sec. 2.4.2, p. 42"),
        # Section 2.5, LQG.
        ThesisClaim("lqg.separation",
                    "The closed-loop poles are the poles of [A - BG] (the LQR loop) and those of [A - HCm] (the "
                    "Kalman filter loop) (eqs. 2.49-2.50).",
                    "sec. 2.5.1, p. 48"),
        ThesisClaim("lqg.invariant_point",
                    "The invariant gain at 10.6 Hz is unchanged [by the LQG compensators] (figs. 2.18, 2.21).",
                    "sec. 2.5.2, p. 49"),
        ThesisClaim("lqg.mu_effect",
                    "Decreasing mu improves the isolation at high frequencies without deterioration of the second "
                    "peaks, whereas decreasing p results in undesirable amplification at the unsprung mass frequency "
                    "(figs. 2.18-2.23).",
                    "sec. 2.5.2, p. 50"),
        ThesisClaim("lqg.printed_compensator_stable",
                    "The printed compensator K(s) (sd measured, p = 1e-5, mu = 1e-6) is the LQG compensator of "
                    "figs. 2.21a-2.23a, which give a stable closed loop.",
                    "sec. 2.6, p. 58"),
        ThesisClaim("ltr.recovery_fails",
                    "The system in this study is non-minimum phase, which causes problems in complete loop recovery.",
                    "sec. 2.5.1, p. 48"),
        # Section 2.6, comparison.
        ThesisClaim("comparison.isolation_order",
                    "At the same value of p, the LQR gives the most improvement in isolation, followed by the LQG "
                    "compensator with sprung mass velocity feedback, and that with suspension deflection feedback.",
                    "sec. 2.6, p. 57"),
        ThesisClaim("comparison.velocity_keeps_second_peaks",
                    "The only design that can maintain the second peaks in their passive shape is sprung mass "
                    "velocity feedback by constant gain.",
                    "sec. 2.6, p. 57"),
        ThesisClaim("comparison.sd_low_frequency",
                    "[The LQG with suspension deflection feedback] is the only design in which the suspension "
                    "deflection gain at low frequencies increases at 20 dB/dec.",
                    "sec. 2.6, p. 58"),
        # Section 2.7, semi-active.
        ThesisClaim("semi_active.lqr_velocity_bands",
                    "Semi-active control can be applied to the LQR and absolute velocity feedback designs at all "
                    "frequencies except for a narrow band at the unsprung mass frequency (figs. 2.24, 2.25).",
                    "sec. 2.7, p. 60"),
        ThesisClaim("semi_active.power_at_modes",
                    "Power is positive at the sprung mass frequency but negative at the unsprung mass frequency for "
                    "all three designs.",
                    "sec. 2.7, p. 60"),
        ThesisClaim("semi_active.lqg_below_passive",
                    "This semi-active LQG design is able to improve isolation without increasing suspension and tire "
                    "deflection above the passive response at all frequencies (fig. 2.26).",
                    "sec. 2.7, p. 61"),
        ThesisClaim("semi_active.lqg_below_passive_time_domain",
                    "This semi-active LQG design is able to improve isolation without increasing suspension and tire "
                    "deflection above the passive response (tested here in the time domain, with a real clipped "
                    "damper on sinusoids and on a random road).",
                    "sec. 2.7, p. 61"),
        ThesisClaim("semi_active.approaches_active",
                    "The active damper ... is shown to have performance superior to the conventional damper and which "
                    "approaches that of a fully-active system.",
                    "sec. 2.7, p. 59"),
        # Chapter 3, the full car.
        ThesisClaim("full_car.lateral_symmetry",
                    "The r.m.s. values are identical at the left and right corners due to lateral symmetry of the "
                    "vehicle (fig. 3.6).",
                    "sec. 3.2.2, p. 83"),
        ThesisClaim("full_car.mean_power_zero",
                    "The mechanical power in an actuator can be either positive or negative ... The average or mean "
                    "value of this power is always zero.",
                    "sec. 3.3, p. 86"),
        ThesisClaim("full_car.speed_trend",
                    "[Fig. 3.5] The r.m.s. acceleration at the driver's seat rises with the vehicle speed.",
                    "sec. 3.2.2, fig. 3.5, p. 83"),
        # Section 4.1, pole placement.
        ThesisClaim("placement.gain_achieves_design",
                    "Once the elements of matrix A are determined to give the desired pole locations, the gain matrix G "
                    "required to achieve such A is G = (B'B)^-1 B' (Ap - A) (eq. 4.6).", "sec. 4.1.1, p. 91"),
        ThesisClaim("placement.decoupling_is_passive",
                    "The elements A(8,1), A(8,8), A(11,8) are zero in the passive system and they remain zero after "
                    "decoupling. Thus in a pure decoupling procedure, no active control is required. The feedback "
                    "gains of absolute body velocity and displacement in Gd are zero.", "sec. 4.1.1, p. 89"),
        ThesisClaim("placement.damping_one_ad",
                    "At 1.0 damping [of the suspension mode], the acceleration was reduced to about 70% or 80% of the "
                    "passive value (fig. 4.2).", "sec. 4.1.3, p. 95"),
        # Section 4.2, full-car LQR.
        ThesisClaim("lqr4.all_below_passive_p1",
                    "As p1 is increased, all three outputs are reduced and they always stay below the passive values "
                    "(fig. 4.12).", "sec. 4.2.2, p. 111"),
        ThesisClaim("lqr4.tire_controllability",
                    "The average tire deflection cannot be arbitrarily reduced when the penalties are varied ... the "
                    "degree of controllability of tire deflection is very low [because the tires are ten times "
                    "stiffer than the springs].", "sec. 4.2.4, p. 118"),
        ThesisClaim("lqr4.p4_shifts_curve",
                    "Increasing p4 means less power is used for the same improvement in isolation.",
                    "sec. 4.2.2, p. 110"),
        ThesisClaim("quarter_car.invariant_point",
                    "There is an invariant point in the acceleration transfer function at 10.6 Hz where the "
                    "gain is always 20 dB, ... no matter what the suspension stiffness and damping are, and "
                    "what kind of control law is implemented in the actuator.",
                    "sec. 2.3, p. 30"),
    )
}


def value(key: str) -> ThesisValue:
    """Return the printed thesis value ``key``; ``KeyError`` lists close keys."""
    try:
        return VALUES[key]
    except KeyError:
        close = [k for k in VALUES if k.split(".")[0] == key.split(".")[0]]
        raise KeyError(f"no thesis value {key!r}; known keys in that part: {close}") from None


def claim(key: str) -> ThesisClaim:
    """Return the thesis statement ``key``."""
    try:
        return CLAIMS[key]
    except KeyError:
        raise KeyError(f"no thesis claim {key!r}; known: {sorted(CLAIMS)}") from None
