"""The real Schur form by LAPACK's dgees, called directly (scipy's ``schur`` adds a workspace query and input
checks to every call, which dominate at the sizes of this course: 14 to 28 states)."""

from __future__ import annotations

import numpy as np
from scipy.linalg.lapack import dgees

__all__ = ["real_schur"]

_LWORK: dict = {}


def _no_sort(re, im):  # dgees callback, unused with sort_t=0
    return None


def _left_half_plane(re, im):
    return re < 0.0


def real_schur(A, *, stable_first: bool = False):
    """``(T, Z, sdim)`` with ``A = Z T Z'``, ``T`` quasi-upper-triangular and ``Z`` orthogonal.

    Parameters
    ----------
    A : numpy.ndarray, shape (n, n)
        Real, finite (not checked here: the callers pass matrices they built).
    stable_first : bool
        Order the eigenvalues with negative real part first; ``sdim`` is then how many there are (else 0).

    Returns
    -------
    T, Z : numpy.ndarray, shape (n, n)
    sdim : int

    Raises
    ------
    numpy.linalg.LinAlgError
        If dgees fails.

    Examples
    --------
    >>> import numpy as np
    >>> T, Z, sdim = real_schur(np.array([[1.0, 2.0], [0.0, -3.0]]), stable_first=True)
    >>> sdim, round(float(T[0, 0]), 6)
    (1, -3.0)
    """
    select = _left_half_plane if stable_first else _no_sort
    sort_t = 1 if stable_first else 0
    n = A.shape[0]
    key = (n, sort_t)
    if key not in _LWORK:
        _LWORK[key] = max(int(dgees(select, A, compute_v=1, sort_t=sort_t, lwork=-1)[-2][0]), 3 * n)
    T, sdim, _, _, Z, _, info = dgees(select, A, compute_v=1, sort_t=sort_t, lwork=_LWORK[key])
    if info != 0:
        raise np.linalg.LinAlgError(f"dgees failed (info {info})")
    return T, Z, int(sdim)
