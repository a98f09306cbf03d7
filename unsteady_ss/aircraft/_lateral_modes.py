"""The lateral-directional modes: spiral, roll subsidence, Dutch roll; their approximations.

Naming (``lateral_modes_of``): each eigenvalue of the state matrix is
one mode (a complex pair once, by its upper member). The oscillatory pair with
most sideslip and yaw in its eigenvector (states scaled ``beta``, ``p
b/(2U)``, ``r b/(2U)``, ``phi``) is the ``"Dutch roll"`` (another pair, the
coupled roll-spiral oscillation of some airplanes, ``"roll-spiral
oscillation"``); of the real modes the fastest is the ``"roll
subsidence"``, the slowest the ``"spiral"`` (a zero one, below
:data:`~unsteady_ss.aircraft._modes.EIGENVALUE_RTOL`, is a neutral spiral:
damping nan, time constant inf) and any between them ``"rigid-body"`` (the
two real roots of a Dutch roll that a yaw damper overdamps; a loop's own
state in which the four take part by more than half). A mode's ``rigid_body_share`` is its
eigenvector's share in those four states. A mode of an unsteady model in
whose eigenvalue the four states participate by half or less is an
``"aerodynamic lag"`` (the fin's lags, the delays' Padé states): the
participation of state k in mode i is ``|w_ik v_ki|`` over its sum over the
states (``W = V^-1``, the left eigenvectors; Pérez-Arriaga, Verghese &
Schweppe 1982), which no scaling of the states changes, whereas the lags'
states (a delay's Padé states, say) may dominate an eigenvector's norm.

The approximations (:func:`~unsteady_ss.lateral_approximations`), in the primed
dimensional derivatives of the state matrix (``L'_x``, ``N'_x`` [1/s^2 per
unit of x], ``Y_x = q S C_yx/m``):

- **(R)** roll subsidence, the roll equation alone (Nelson 1998, Ch. 5):
  ``lambda_R = L'_p``;
- **(S)** spiral, the ratio of the lateral quartic's last two coefficients
  with their dominant terms (Etkin & Reid 1996, Ch. 6; Cook 2013, Ch. 7):
  ``lambda_S = -(g/U)(L'_b N'_r - L'_r N'_b)/(L'_b N'_p - L'_p N'_b)``;
- **(D)** Dutch roll, the sideslip and yaw equations without roll (Nelson
  1998, Ch. 5): ``omega_n^2 = (Y_b N'_r - N'_b Y_r + U N'_b)/U``,
  ``2 zeta omega_n = -(Y_b + U N'_r)/U``.
"""

from __future__ import annotations

import numpy as np

from ._modes import EIGENVALUE_RTOL, Mode, ModeTable

__all__ = ["LATERAL_MODE_NAMES", "lateral_approximations_of", "lateral_modes_of"]

#: The names of the lateral-directional modes.
LATERAL_MODE_NAMES = ("spiral", "roll subsidence", "Dutch roll", "roll-spiral oscillation")


def lateral_modes_of(a, index, airspeed, span):
    """The :class:`ModeTable` of the lateral state matrix `a` (checked by the caller).

    Parameters
    ----------
    a : ndarray
        The state matrix [1/s].
    index : sequence of int
        The indices of ``beta, p, r, phi`` among the states.
    airspeed, span : float
        ``U`` [m/s] and ``b`` [m]: the rates scaled by ``b/(2U)``.
    """
    scale = np.ones(a.shape[0])
    scale[index[1]] = scale[index[2]] = span / (2.0 * airspeed)
    values, vectors = np.linalg.eig(a)
    lags = [False] * len(values)
    if a.shape[0] > len(index):  # participation of the rigid-body states in each mode
        part = np.abs(np.linalg.inv(vectors).T * vectors)
        lags = np.sum(part[list(index)], axis=0) <= 0.5 * np.sum(part, axis=0)
    rows = []
    for lam, vec, lag in zip(values, vectors.T, lags, strict=True):
        mag = abs(lam)
        if lam.imag < -EIGENVALUE_RTOL * max(1.0, mag):
            continue  # the pair's lower member
        v = np.abs(vec * scale)
        v = v / np.linalg.norm(v)
        share = float(np.sum(v[list(index)] ** 2))
        real = abs(lam.imag) <= EIGENVALUE_RTOL * max(1.0, mag)
        lam = complex(lam.real) if real else complex(lam)
        rows.append([lam, share, float(v[index[0]] ** 2 + v[index[2]] ** 2), real, lag])
    named = [_mode("aerodynamic lag", r[0], r[1]) for r in rows if r[4]]
    rows = [r for r in rows if not r[4]]
    pairs = sorted((r for r in rows if not r[3]), key=lambda r: -r[2])
    for k, (lam, share, *_) in enumerate(pairs):
        named.append(_mode("Dutch roll" if k == 0 else "roll-spiral oscillation", lam, share))
    reals = sorted((r for r in rows if r[3]), key=lambda r: abs(r[0]))
    for k, (lam, share, *_) in enumerate(reals):  # the slowest, the fastest, between them
        name = ("roll subsidence" if k == len(reals) - 1 else "spiral" if k == 0
                else "rigid-body")
        named.append(_mode(name, lam, share))
    named.sort(key=lambda m: m.natural_frequency)
    return ModeTable(tuple(named))


def _mode(name, lam, share):
    """The :class:`Mode` `name` of the eigenvalue `lam` with its rigid-body share."""
    if abs(lam) < EIGENVALUE_RTOL:  # neutral (a spiral on its boundary)
        return Mode(name, complex(0.0), 0.0, float("nan"), float("inf"), share)
    mode = Mode.of(name, lam)
    return Mode(name, mode.eigenvalue, mode.natural_frequency, mode.damping_ratio,
                mode.time_constant, share)


def lateral_approximations_of(a, index, airspeed, gravity):
    """The approximate modes (R), (S), (D) from the 4-state lateral matrix `a`.

    Parameters
    ----------
    a : ndarray
        The quasi-steady state matrix (rows ``beta`` as ``Y/(m U)`` and the
        kinematic terms, ``p`` and ``r`` the primed moments).
    index : sequence of int
        The indices of ``beta, p, r, phi``.
    airspeed, gravity : float
        ``U`` [m/s], ``g`` [m/s^2].
    """
    b, p, r, _ = index
    u = airspeed
    l_b, l_p, l_r = a[p, b], a[p, p], a[p, r]
    n_b, n_p, n_r = a[r, b], a[r, p], a[r, r]
    y_b, y_r = u * a[b, b], u * (a[b, r] + 1.0)  # beta' = Y_b b/U + (Y_r/U - 1) r + ...
    roll = l_p  # (R)
    spiral = -(gravity / u) * (l_b * n_r - l_r * n_b) / (l_b * n_p - l_p * n_b)  # (S)
    trace = (y_b + u * n_r) / u  # (D): lambda^2 - trace lambda + omega_n^2 = 0
    square = (y_b * n_r - n_b * y_r + u * n_b) / u  # (D)
    dutch = max(np.roots([1.0, -trace, square]).astype(complex), key=lambda z: (z.imag, z.real))
    return ModeTable(tuple(sorted((_mode("spiral", complex(spiral), None),
                                   _mode("roll subsidence", complex(roll), None),
                                   _mode("Dutch roll", complex(dutch), None)),
                                  key=lambda m: m.natural_frequency)))
