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

VALUES: dict[str, ThesisValue] = _values(
    *QUARTER_CAR_PARAMETERS.values(),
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
