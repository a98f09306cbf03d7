"""Defaults, tolerances and grids shared by several modules: each defined once.

Every value that more than one function uses as a default lives here, with
the reason for its value; a module that needs one imports it by name.
"""

from __future__ import annotations

__all__ = [
    "EI_BAND",
    "EI_MAX_ORDER",
    "EI_RTOL",
    "EI_SAMPLES",
    "EXCLUDE_HALFWIDTH",
    "FEEDTHROUGH_RTOL",
    "FIT_GRID_POINTS",
    "FIT_WINDOW",
    "PADE_ORDER",
    "SHED_VORTEX_X0",
    "UNIFORM_SPACING_EPS",
    "UNIFORM_SPACING_RTOL",
    "WAKE_SPEED_RATIO",
    "WING_TERMS",
]

#: Reduced-frequency band (rad per wing half-chord) on which the Ei-term
#: model of Eq. 17 is fitted and checked: the band of the paper's Fig. 5.
#: Eq. 17 is a low-frequency model (its ``|C_Lt|`` grows like omega above it).
EI_BAND = (0.0, 0.5)

#: Relative tolerance of the Ei-term rational model on :data:`EI_BAND`
#: (``max |R - E| / max |E|``); 7 states meet it for the Jones-Fehlner tail.
EI_RTOL = 1e-3

#: Largest Ei-term model order tried before :func:`fit_ei_term` gives up.
EI_MAX_ORDER = 16

#: Window ``0 <= s <= FIT_WINDOW`` wing half-chords on which the constants of
#: Eq. 15-16 are fitted and compared (with it the downwash fit of the
#: Jones-Fehlner example lands near the paper's g, h).
FIT_WINDOW = 30.0

#: Samples of the fit window (uniform grid).
FIT_GRID_POINTS = 3001

#: Half-width (wing half-chords) of the window around the downwash pole left
#: out of the g, h fit and of the Eq. 16 error: any mismatch of pole
#: strengths grows without bound there.
EXCLUDE_HALFWIDTH = 0.5

#: A channel's feedthrough ``D_ij`` smaller than this fraction of its largest
#: gain ``|H_ij(i omega)|`` (about the model's own frequencies) is rounding
#: and taken as none. The gust models' feedthroughs cancel analytically (the
#: downwash's exponential fit starts at the Ei model's ``r_g E_i(inf)``) and
#: leave ~1e-16 of the gain in float (the 747's n_z: 1.0e-18 against a gain
#: of 0.067 per m/s); a true one is far larger (its n_z from the elevator:
#: 0.31 against 11.5, 2.7e-2).
FEEDTHROUGH_RTOL = 1e-10

#: Exponential terms of the wing-lift (Eq. 12) fit of an aircraft model.
WING_TERMS = 2

#: Initial distance of the shed vortex behind the 3/4-chord line, in each
#: surface's own half-chords (Eq. 12-14 take 1).
SHED_VORTEX_X0 = 1.0

#: Speed of the tail's shed vortex over U in Eq. 14 (1: the printed reading).
WAKE_SPEED_RATIO = 1.0

#: Order of the Pade approximation of the pure-delay downwash model (the
#: classical l_t/U lag compared with Eq. 17 in Fig. 5).
PADE_ORDER = 6

#: Samples of the band on which the Ei-term model is fitted (denser near
#: omega = 0, where E has its p ln p branch point).
EI_SAMPLES = 300

#: A sample grid is uniform when every spacing is within this fraction of the
#: mean spacing. ``numpy.linspace`` grids of 10^6 points vary by ~1e-10
#: through rounding; treating a grid within 1e-9 as uniform changes results
#: by that relative amount only (first-order hold, Duhamel convolutions).
UNIFORM_SPACING_RTOL = 1e-9

#: Besides :data:`UNIFORM_SPACING_RTOL` of it, a spacing may differ from
#: the mean by this many machine epsilons of the largest ``|time|``: the
#: float64 resolution of the times (at most half the mean spacing).
#: A Unix time stamp (1.7e9 s) is held to 2.4e-7 s only, so the steps of a
#: 50 Hz record differ by that (1e-5 of the step); the stamp and the step
#: are each rounded once, a time converted from ms once more. ``4 eps |t|`` is
#: 1.5e-6 s at 1.7e9 s and 4.4e-14 s at 50 s, where the relative tolerance
#: rules.
UNIFORM_SPACING_EPS = 4.0
