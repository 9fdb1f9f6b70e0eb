"""Generic linear systems: nothing here knows about cars.

- :mod:`.system`: :class:`LinearSystem` (``x' = A x + B w``, ``y = C x + D w``) and
  :class:`UnstableSystemError`
- :mod:`.feedback`: closing a plant (``A, B, L, C, D, F``) with a state-feedback gain or a
  dynamic compensator
- :mod:`.frequency`: batched frequency responses, dB, slopes and asymptotes
- :mod:`.covariance`: checked Lyapunov solutions and white-noise rms values
- :mod:`.modes`: natural frequencies, damping ratios and mode shapes
- :mod:`.schur`: the real Schur form by LAPACK directly (optionally the stable eigenvalues first)
"""

from .covariance import LyapunovError, solve_lyapunov, white_noise_covariance, white_noise_rms
from .feedback import compensator_feedback, open_loop, state_feedback
from .frequency import frequency_response, log_frequencies, magnitude_db, steady_state_response
from .modes import Mode, modes_of
from .schur import real_schur
from .system import LinearSystem, UnstableSystemError

__all__ = [
    "LinearSystem", "UnstableSystemError", "open_loop", "state_feedback", "compensator_feedback",
    "frequency_response", "steady_state_response", "log_frequencies", "magnitude_db", "solve_lyapunov", "white_noise_covariance",
    "white_noise_rms", "LyapunovError", "Mode", "modes_of", "real_schur",
]
