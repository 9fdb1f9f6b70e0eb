"""Closed loops of a plant with a control law, as plain state-space arrays.

A *plant* is any object with the arrays ``A`` (n x n), ``B`` (n x m, control
inputs), ``L`` (n x r, disturbance inputs), ``C`` (p x n) and ``D`` (p x m),
and the tuples ``output_names`` and ``state_names`` (the quarter car and the
full car both are). A closed loop is a :class:`LinearSystem` from the
disturbance to the plant outputs (and optionally to the control force).

Sign conventions follow the thesis: state feedback is ``u = -G x`` (eq. 2.19)
and a dynamic compensator is ``u = -K(s) y_m``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ._validation import finite_array


class UnstableSystemError(ValueError):
    """Raised where a quantity only exists for an asymptotically stable system."""


@dataclass(frozen=True)
class LinearSystem:
    """A continuous-time system ``x' = A x + B w``, ``y = C x + D w``.

    Attributes
    ----------
    A, B, C, D : numpy.ndarray
        Shapes (n, n), (n, r), (p, n), (p, r).
    input_names, output_names, state_names : tuple of str
        Names of the r inputs, p outputs and n states.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    input_names: tuple = field(default=())
    output_names: tuple = field(default=())
    state_names: tuple = field(default=())

    def __post_init__(self):
        A = finite_array("A", self.A)
        if A.ndim != 2 or A.shape[0] != A.shape[1]:
            raise ValueError(f"A must be square, got shape {A.shape}")
        n = A.shape[0]
        B = finite_array("B", np.atleast_2d(self.B) if np.ndim(self.B) else self.B, (n, None))
        C = finite_array("C", self.C, (None, n))
        D = finite_array("D", self.D, (C.shape[0], B.shape[1]))
        for name, arr in zip("ABCD", (A, B, C, D)):
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)
        for attr, size in (("input_names", B.shape[1]), ("output_names", C.shape[0]), ("state_names", n)):
            names = tuple(getattr(self, attr)) or tuple(f"{attr[0]}{i}" for i in range(size))
            if len(names) != size:
                raise ValueError(f"{attr} must have {size} entries, got {len(names)}")
            object.__setattr__(self, attr, names)

    @property
    def poles(self) -> np.ndarray:
        """Eigenvalues of ``A`` (rad/s)."""
        return np.linalg.eigvals(self.A)

    @property
    def max_real_part(self) -> float:
        """Largest real part of the poles (rad/s); negative means stable."""
        return float(np.max(self.poles.real))

    @property
    def is_stable(self) -> bool:
        """True when every pole has a negative real part."""
        return self.max_real_part < 0.0

    def require_stable(self, what: str = "the closed loop") -> None:
        """Raise :class:`UnstableSystemError` unless the system is stable."""
        if not self.is_stable:
            raise UnstableSystemError(
                f"{what} is not asymptotically stable (largest pole real part "
                f"{self.max_real_part:+.4g} rad/s); its steady-state response does not exist"
            )

    def output(self, name: str) -> "LinearSystem":
        """The single-output system for output ``name``."""
        i = self.output_index(name)
        return LinearSystem(self.A, self.B, self.C[i:i + 1], self.D[i:i + 1], self.input_names,
                            (name,), self.state_names)

    def output_index(self, name: str) -> int:
        """Index of output ``name``; ``ValueError`` lists the outputs."""
        try:
            return self.output_names.index(name)
        except ValueError:
            raise ValueError(f"unknown output {name!r}; this system has {self.output_names}") from None

    def to_control(self):
        """The same system as a :class:`control.StateSpace`."""
        import control

        return control.ss(self.A, self.B, self.C, self.D, inputs=list(self.input_names),
                          outputs=list(self.output_names), states=list(self.state_names))


def _require_plant(plant):
    for attr in ("A", "B", "L", "C", "D"):
        if not hasattr(plant, attr):
            raise TypeError(f"plant must have arrays A, B, L, C, D; {type(plant).__name__} has no {attr}")


def open_loop(plant) -> LinearSystem:
    """The uncontrolled plant (``u = 0``) from its disturbance to its outputs."""
    _require_plant(plant)
    return LinearSystem(plant.A, plant.L, plant.C, np.zeros((plant.C.shape[0], plant.L.shape[1])),
                        _disturbance_names(plant), tuple(plant.output_names), tuple(plant.state_names))


def state_feedback(plant, gain, *, include_control: bool = False) -> LinearSystem:
    """Close the loop ``u = -G x`` and return the system from disturbance to outputs.

    Parameters
    ----------
    plant : object with A, B, L, C, D
        The open-loop plant (see the module docstring).
    gain : array_like, shape (m, n) or (n,) for a single actuator, or None
        State-feedback gain ``G``; ``None`` means no control (the passive plant).
    include_control : bool
        Append the control force(s) ``u`` to the outputs (named ``"u"`` or ``"u1"``...).

    Returns
    -------
    LinearSystem
        ``A - B G``, ``L``, ``C - D G``, zero feedthrough.
    """
    _require_plant(plant)
    n, m = plant.B.shape
    G = np.zeros((m, n)) if gain is None else _gain_matrix(gain, m, n)
    A = plant.A - plant.B @ G
    C = plant.C - plant.D @ G
    names = tuple(plant.output_names)
    if include_control:
        C = np.vstack([C, -G])
        names += _control_names(m)
    return LinearSystem(A, plant.L, C, np.zeros((C.shape[0], plant.L.shape[1])),
                        _disturbance_names(plant), names, tuple(plant.state_names))


def compensator_feedback(plant, compensator: LinearSystem, measurement, *,
                         include_control: bool = False) -> LinearSystem:
    """Close the loop ``u = -K(s) y_m`` with a dynamic compensator ``K``.

    Parameters
    ----------
    plant : object with A, B, L, C, D
        The open-loop plant.
    compensator : LinearSystem
        ``K(s)``: states ``xk``, input ``y_m`` (q entries), output the
        negative control force: ``u = -(Ck xk + Dk y_m)``.
    measurement : array_like, shape (q, n)
        Measured outputs ``y_m = C_m x`` (no feedthrough from u).
    include_control : bool
        Append the control force(s) ``u`` to the outputs.

    Returns
    -------
    LinearSystem
        States ``[x; xk]``, input the disturbance, outputs the plant outputs.
    """
    _require_plant(plant)
    n, m = plant.B.shape
    Cm = finite_array("measurement", np.atleast_2d(measurement), (None, n))
    q = Cm.shape[0]
    if compensator.B.shape[1] != q:
        raise ValueError(f"compensator takes {compensator.B.shape[1]} inputs but the measurement has {q} rows")
    if compensator.C.shape[0] != m:
        raise ValueError(f"compensator gives {compensator.C.shape[0]} outputs but the plant has {m} control inputs")
    Ak, Bk, Ck, Dk = compensator.A, compensator.B, compensator.C, compensator.D
    nk = Ak.shape[0]
    A = np.block([[plant.A - plant.B @ Dk @ Cm, -plant.B @ Ck], [Bk @ Cm, Ak]])
    L = np.vstack([plant.L, np.zeros((nk, plant.L.shape[1]))])
    C = np.hstack([plant.C - plant.D @ Dk @ Cm, -plant.D @ Ck])
    names = tuple(plant.output_names)
    if include_control:
        C = np.vstack([C, np.hstack([-Dk @ Cm, -Ck])])
        names += _control_names(m)
    states = tuple(plant.state_names) + tuple(f"xk{i + 1}" for i in range(nk))
    return LinearSystem(A, L, C, np.zeros((C.shape[0], L.shape[1])), _disturbance_names(plant), names, states)


def _gain_matrix(gain, m: int, n: int) -> np.ndarray:
    G = np.asarray(gain, dtype=float)
    if G.ndim == 1 and m == 1:
        G = G[None, :]
    return finite_array("gain", G, (m, n))


def _control_names(m: int) -> tuple:
    return ("u",) if m == 1 else tuple(f"u{i + 1}" for i in range(m))


def _disturbance_names(plant) -> tuple:
    names = getattr(plant, "disturbance_names", None)
    return tuple(names) if names else tuple(f"w{i + 1}" for i in range(plant.L.shape[1]))
