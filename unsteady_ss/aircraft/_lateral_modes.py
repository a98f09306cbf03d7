"""The lateral-directional modes: spiral, roll subsidence, Dutch roll; their approximations.

Naming (``lateral_modes_of``): each eigenvalue of the state matrix is
one mode (a complex pair once, by its upper member). The rigid states are
``beta, p, r, phi`` and ``psi`` when the model has it (``heading=True``). The
participation of state k in mode i is ``|w_ik v_ki|`` over its sum over the
states (``W = V^-1``, the left eigenvectors; Pérez-Arriaga, Verghese &
Schweppe 1982): no scaling of the states changes it, so a loop's washout
realised in tenths names the modes as the unscaled one. A mode is the rigid
body's if the rigid states take part in it by more than
:data:`~unsteady_ss.aircraft._modes.RIGID_BODY_SHARE` of its participation,
else it is an ``"aerodynamic lag"`` (the fin's lags, a delay's Padé states,
a loop's filter or actuator), with one exception below (the spiral). Each
mode is then named by the rigid state that takes the largest part in it
(its *lead*), not by its speed:

- ``"spiral"``: the slowest real mode led by ``phi``, whatever its
  participation (a washout sets the spiral's speed at high yaw-damper gain
  and takes most of its participation, 0.65 at gain 8 with a 1 s washout on
  the Navion, 0.98 at gain 200, while its eigenvector stays a roll-off in
  ``phi``, 0.97; no loop's mode of the Navion's yaw dampers is led by
  ``phi``). A zero one, below
  :data:`~unsteady_ss.aircraft._modes.EIGENVALUE_RTOL`, is a neutral spiral:
  damping nan, time constant inf;
- ``"roll subsidence"``: the rigid real mode led by ``p`` (the one ``p``
  takes most part in, if several). Where a loop couples the roll into a pair
  (a yaw damper at gain 1 through a 20 rad/s actuator: ``-7.57 +- 2.01j``)
  no real mode is led by ``p`` and the table has no roll subsidence: the
  pair is a ``"rigid-body"`` one (below), not an oscillating roll;
- ``"Dutch roll"``: of the rigid pairs in which ``beta`` takes more part
  than ``p`` (a sideslip, not a roll), the one ``beta`` takes most part in.
  Sideslip, not yaw rate: a yaw damper feeds ``r`` back and shares its
  participation with the loop's states, so ``r`` leads a loop's fast pairs;
- ``"roll-spiral oscillation"``: of the other rigid pairs, the one ``p`` and
  ``phi`` take most part in, if more than ``beta`` and ``r`` do (a roll and
  a spiral coupled);
- ``"heading"``: the rigid real mode led by ``psi`` (its zero root, neutral);
- ``"rigid-body"``: any other rigid mode: the real roots led by ``beta`` or
  ``r`` of a Dutch roll that a yaw damper overdamps (the table then has no
  ``"Dutch roll"``), a second real mode led by ``phi`` or ``p``, a rigid pair
  that matches none of the above.

No two modes get one textbook name. A mode's ``rigid_body_share`` is its
eigenvector's share in the rigid states (``p`` and ``r`` as ``p b/(2U)``,
``r b/(2U)``; 2-norm): what it reports, not what names it, since it depends
on how a loop's states are scaled.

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

__all__ = ["LATERAL_MODE_NAMES", "lateral_approximations_of", "lateral_modes_of"]

#: The names of the lateral-directional modes (``"heading"``: the zero root of
#: ``psi``, in a model with ``heading=True``).
LATERAL_MODE_NAMES = ("spiral", "roll subsidence", "Dutch roll", "roll-spiral oscillation",
                      "heading")
#: The lead of a mode, by the position of its rigid state in ``beta, p, r, phi, psi``.
_LEADS = ("beta", "p", "r", "phi", "psi")


def lateral_modes_of(a, index, airspeed, span):
    """The :class:`ModeTable` of the lateral state matrix `a` (checked by the caller).

    Parameters
    ----------
    a : ndarray
        The state matrix [1/s].
    index : sequence of int
        The indices of ``beta, p, r, phi`` among the states, and of ``psi``
        after them when the model has it.
    airspeed, span : float
        ``U`` [m/s] and ``b`` [m]: the rates scaled by ``b/(2U)``.
    """
    index = list(index)
    scale = np.ones(a.shape[0])
    scale[index[1]] = scale[index[2]] = span / (2.0 * airspeed)
    values, vectors = np.linalg.eig(a)
    part = np.abs(np.linalg.inv(vectors).T * vectors)
    part = part / np.sum(part, axis=0)  # each mode's participation, summing to 1
    rows = []
    for lam, vec, taking in zip(values, vectors.T, part.T, strict=True):
        mag = abs(lam)
        if lam.imag < -EIGENVALUE_RTOL * max(1.0, mag):
            continue  # the pair's lower member
        v = np.abs(vec * scale)
        share = float(np.sum(v[index] ** 2) / np.sum(v ** 2))
        real = abs(lam.imag) <= EIGENVALUE_RTOL * max(1.0, mag)
        rows.append({"lam": complex(lam.real) if real else complex(lam), "share": share,
                     "real": real, "part": dict(zip(_LEADS, taking[index], strict=False))})
    names = _names(rows)
    named = [_mode(name, r["lam"], r["share"]) for name, r in zip(names, rows, strict=True)]
    named.sort(key=lambda m: m.natural_frequency)
    return ModeTable(tuple(named))


def _names(rows):
    """The name of each mode of `rows` by its lead (the module notes)."""
    names = []
    for r in rows:
        rigid = sum(r["part"].values()) > RIGID_BODY_SHARE
        r["lead"] = max(r["part"], key=r["part"].get)
        names.append("rigid-body" if rigid else "aerodynamic lag")
    real = [k for k, r in enumerate(rows) if r["real"]]
    pairs = [k for k, r in enumerate(rows) if not r["real"]]
    spiral = [k for k in real if rows[k]["lead"] == "phi"
              and rows[k]["part"]["phi"] > EIGENVALUE_RTOL]
    if spiral:
        names[min(spiral, key=lambda k: abs(rows[k]["lam"]))] = "spiral"
    for name, lead in (("roll subsidence", "p"), ("heading", "psi")):
        found = [k for k in real if names[k] == "rigid-body" and rows[k]["lead"] == lead]
        if found:
            names[max(found, key=lambda k: rows[k]["part"][lead])] = name
    sideslips = [k for k in pairs if names[k] == "rigid-body"
                 and rows[k]["part"]["beta"] > rows[k]["part"]["p"]]
    if sideslips:
        names[max(sideslips, key=lambda k: rows[k]["part"]["beta"])] = "Dutch roll"
    rolls = [k for k in pairs if names[k] == "rigid-body" and _roll(rows[k]) > 0.0]
    if rolls:
        names[max(rolls, key=lambda k: _roll(rows[k]))] = "roll-spiral oscillation"
    return names


def _roll(row):
    """How much more ``p`` and ``phi`` take part in the mode `row` than ``beta`` and ``r``."""
    taking = row["part"]
    return taking["p"] + taking["phi"] - taking["beta"] - taking["r"]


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
