"""The lateral-directional modes: spiral, roll subsidence, Dutch roll; their approximations.

Naming (``lateral_modes_of``): each eigenvalue of the state matrix is
one mode (a complex pair once, by its upper member). A mode's
``rigid_body_share`` is its eigenvector's share in ``beta``, ``p b/(2U)``,
``r b/(2U)``, ``phi`` (2-norm). A mode of a model with more states (the fin's
lags, a delay's Padé states, a loop's filter or actuator) is the rigid
body's only if those four states take part in it by more than
:data:`~unsteady_ss.aircraft._modes.RIGID_BODY_SHARE` of its participation
*and* by more than :data:`LAG_MOTION_SHARE` of its eigenvector; otherwise it
is an ``"aerodynamic lag"``. The participation of state k in mode i is
``|w_ik v_ki|`` over its sum over the states (``W = V^-1``, the left
eigenvectors; Pérez-Arriaga, Verghese & Schweppe 1982), which no scaling of
the states changes, whereas the lags' states (a delay's Padé states, copies
of ``beta``) may dominate an eigenvector's norm: the unsteady Navion's Dutch
roll has a share of 0.35 and a participation of 0.98. Participation alone
cannot tell the mode of a yaw-rate loop and its actuator, though: the two
states take part equally (0.50 to 0.70 with a 20 rad/s actuator at gains 1
to 100) while the rigid body hardly moves (eigenvector shares 0.05 to 0). Of
the rigid-body modes, the oscillatory pair with most sideslip and yaw in its
eigenvector is the ``"Dutch roll"`` (another pair, the coupled roll-spiral
oscillation of some airplanes, ``"roll-spiral oscillation"``); of the real
modes the fastest is the ``"roll subsidence"``, the slowest the
``"spiral"`` (a zero one, below
:data:`~unsteady_ss.aircraft._modes.EIGENVALUE_RTOL`, is a neutral spiral:
damping nan, time constant inf) and any between them ``"rigid-body"`` (the
two real roots of a Dutch roll that a yaw damper overdamps).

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

from ._modes import EIGENVALUE_RTOL, RIGID_BODY_SHARE, Mode, ModeTable

__all__ = ["LAG_MOTION_SHARE", "LATERAL_MODE_NAMES", "lateral_approximations_of",
           "lateral_modes_of"]

#: The names of the lateral-directional modes.
LATERAL_MODE_NAMES = ("spiral", "roll subsidence", "Dutch roll", "roll-spiral oscillation")
#: A mode of a lateral model with more states whose eigenvector has this share
#: or less in ``beta, p b/(2U), r b/(2U), phi`` is a lag's or a loop's own
#: (its actuator moves, the airplane hardly does), however the states take
#: part in it. Measured on the Navion's yaw dampers: at most 0.05 in such
#: modes, at least 0.12 in rigid-body ones (0.35, the unsteady Dutch roll,
#: 0.46, the Dutch roll with a 20 rad/s actuator at gain 0.5), so not
#: :data:`~unsteady_ss.aircraft._modes.RIGID_BODY_SHARE`, which would lose both.
LAG_MOTION_SHARE = 0.1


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
    if a.shape[0] > len(index):  # participation and share of the rigid-body states
        part = np.abs(np.linalg.inv(vectors).T * vectors)
        moves = np.abs(vectors * scale[:, None]) ** 2
        lags = ((np.sum(part[list(index)], axis=0) <= RIGID_BODY_SHARE * np.sum(part, axis=0))
                | (np.sum(moves[list(index)], axis=0) <= LAG_MOTION_SHARE * np.sum(moves, axis=0)))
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
