"""Control designs: each takes model matrices and returns gains or compensators (plain functions).

- :mod:`.lqr`: the output-weighted linear-quadratic regulator (thesis sec. 2.4.1, 4.2)
- :mod:`.feedback`: sprung-mass (absolute) velocity feedback, "skyhook" (sec. 2.4.2)
- :mod:`.lqg`: Kalman filter, LQG compensator and loop transfer recovery (sec. 2.5)
- :mod:`.semi_active`: power-sign analysis and semi-active devices (sec. 2.7)
"""
