"""suspension_lib: the models, designs and checks behind the Active Suspension Control course.

The course rebuilds C. Yue, *Control Law Designs for Active Suspensions in
Automotive Vehicles*, S.M. thesis, MIT, 1988, as an executable book.

Data flows one way::

    models -> designs -> closed loop -> responses (frequency | random | time) -> checks -> scorecard

Public names
------------
QuarterCarParams, QuarterCar
    The two-mass quarter car of the thesis' chapter 2 (:mod:`.quarter_car`).
LinearSystem, state_feedback, compensator_feedback, UnstableSystemError
    Closed loops as state-space arrays (:mod:`.closed_loop`).
frequency_response
    Batched frequency response of any closed loop (:mod:`.frequency`).
solve_lyapunov, white_noise_rms
    Checked covariance analysis (:mod:`.covariance`).
FullCarParams, FullCar, RillRoad, rms_response
    The seven-d.o.f. full car, Rill's random road and the delayed-input covariance (thesis chapter 3).
Scorecard
    Checks against the thesis' printed numbers (:mod:`.checks`, data in :mod:`.thesis`).
"""

from .checks import Scorecard, ThesisCheckFailed
from .closed_loop import LinearSystem, UnstableSystemError, compensator_feedback, open_loop, state_feedback
from .covariance import LyapunovError, solve_lyapunov, white_noise_rms
from .frequency import frequency_response, magnitude_db
from .modes import Mode, modes_of
from .full_car import FullCar, FullCarParams
from .quarter_car import QuarterCar, QuarterCarParams
from .random_response import rms_response
from .road import RillRoad

__version__ = "0.1.0"

__all__ = [
    "QuarterCar", "QuarterCarParams", "LinearSystem", "UnstableSystemError", "state_feedback",
    "compensator_feedback", "open_loop", "frequency_response", "magnitude_db", "solve_lyapunov",
    "white_noise_rms", "LyapunovError", "Scorecard", "ThesisCheckFailed", "Mode", "modes_of",
    "FullCar", "FullCarParams", "rms_response", "RillRoad",
]
