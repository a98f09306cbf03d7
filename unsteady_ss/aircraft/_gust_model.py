"""The gust input ``w_gust`` of the longitudinal models.

:func:`add_gust` rewires the aerodynamic blocks of
:func:`unsteady_ss.longitudinal_model` so that the wing's lift block sees
``alpha_w = alpha + alpha_g_w``, the downwash at the tail is
``eps = eps_alpha + eps_gust`` and the tail's angle of attack is
``alpha_t = alpha - eps + alpha_g_t``, with the gust blocks of
:mod:`unsteady_ss.aero._gust_penetration` (P1-P3) from ``w_gust`` [m/s,
positive up]. Every other block is left as it is, so a model without the
gust is unchanged.

What the gust does (derivations in :mod:`unsteady_ss.aero._gust_penetration`):

* the wing sees ``alpha_gust = w_gust/U`` through the gust's effective angle
  (the chordwise penetration, :func:`unsteady_ss.gust_effective_angle`,
  3 lag states ``alpha_g_w_*``) and then its own lift lags (Eq. 12): its
  gust lift grows like the finite-wing gust function
  (:func:`unsteady_ss.finite_wing_kussner`);
* the tail sees it ``l_t/U`` later (Padé delay, states ``gust_delay_*``, its
  order the lowest within 1e-3 on reduced frequencies 0-0.5), through the
  same effective angle in tail half-chords (``alpha_g_t_*``) and its lift
  lag (Eq. 15);
* the tail also sees the downwash of the wing's gust circulation
  (``eps_gust``: states ``ei_gust_*`` and ``eps_gust_lag*``), the one-vortex
  ring of Eq. 3-6 with the circulation growing like the gust function;
* the rigid body's own aerodynamic alpha terms (``C_x_alpha``, ``-C_D0
  alpha`` of Eq. 19, the wing-body ``C_m_alpha`` of the complete equations)
  see the aerodynamic angle ``alpha + alpha_g_w`` too (the rigid body's
  input ``alpha_g_w`` that :func:`unsteady_ss.longitudinal_model` adds with
  ``gust=True``; the same column as ``alpha``'s), so a steady updraft leaves the aircraft's aerodynamic
  angle unchanged: ``u, theta, n_z -> 0``, ``alpha -> -w/U``;
* the quasi-steady model (the paper's, every indicial function at its
  final value) keeps only the penetration delay: the wing sees ``alpha +
  w/U``, the downwash is ``(d eps/d alpha) w/U`` at once, the tail ``alpha
  - eps + w(t - l_t/U)/U``;
* with ``aero.gust_downwash == "superposed"`` the gust's downwash is not
  the ring's: the alpha downwash chain (Eq. 16-17) is driven by the wing's
  angle ``alpha_w`` (Eq. 13 superposed over the gust's effective angle,
  (P4) of :mod:`unsteady_ss.aero._gust_penetration`), and its ``eps`` is
  the whole downwash (no ``eps_gust`` states);
* the textbook alpha-dot model lags the downwash by ``tau = l_t/U`` for
  the gust as for alpha (the downwash of the wing's gust circulation
  travels to the tail with the flow): ``eps_gust = (d eps/d alpha) w(t -
  tau)/U`` from the delayed gust signal ``alpha_gust_t``, so the tail's gust
  angle is ``(1 - d eps/d alpha) w(t - tau)/U`` (Etkin 1972, ch. 13).

The gust fits (:func:`unsteady_ss.fit_gust_penetration`) are made for the
aircraft's geometry (cached), whatever `fits` the model was given.
"""

from __future__ import annotations

import functools

from ..aero import fit_gust_penetration, gust_chain, gust_junctions

__all__ = ["GUST_INPUT", "add_gust", "gust_inputs"]

#: Name of the gust input of the longitudinal models [m/s, positive up].
GUST_INPUT = "w_gust"
# The signals of the alpha downwash chain (Eq. 16-17) whose input is alpha.
_DOWNWASH_SIGNALS = frozenset({"eps", "eps_regular", "ei"})
#: Airframes whose gust fits ``add_gust`` keeps at hand (the fits are kept
#: per geometry by ``fit_gust_penetration``; this skips making and checking
#: the geometry and the options at each build, 0.1 ms).
GUST_FIT_CACHE_SIZE = 32


@functools.lru_cache(maxsize=GUST_FIT_CACHE_SIZE)
def _gust_fit(airframe):
    """The gust fits of `airframe`'s wing-tail geometry (kept)."""
    return fit_gust_penetration(airframe.wing_tail_geometry())


def _rewire(blocks, superposed):
    """Rename the wing's input and the downwash output, drop the alpha_t junction.

    `superposed`: the downwash chain's input is renamed instead (``alpha ->
    alpha_w``, (P4)), its output ``eps`` kept.
    """
    out = []
    found = {"wing": False, "eps": False, "alpha_t": False}
    for block in blocks:
        if "alpha_t" in block.output_labels and block.nstates == 0 and "eps" in block.input_labels:
            found["alpha_t"] = True
            continue  # replaced by alpha - eps + alpha_g_t
        if "CL_w" in block.output_labels:
            found["wing"] = True
            block = block.renamed(inputs={"alpha": "alpha_w"})
        if "eps" in block.output_labels:
            found["eps"] = True
            if not superposed:
                block = block.renamed(outputs={"eps": "eps_alpha"})
        if superposed and "alpha" in block.input_labels and _DOWNWASH_SIGNALS & set(
                block.output_labels):
            block = block.renamed(inputs={"alpha": "alpha_w"})  # (P4): Eq. 9 of alpha_w
        out.append(block)
    missing = [k for k, v in found.items() if not v]
    if missing:
        raise RuntimeError(f"add_gust: no block found for {missing} (the model's structure "
                           "changed)")
    return out


def add_gust(blocks, ac, aero):
    """The blocks of a longitudinal model with the gust input ``w_gust`` added.

    Parameters
    ----------
    blocks : list of NamedBlock
        The model's blocks (rigid body, wing lift with input ``alpha`` and
        output ``CL_w``, the downwash with output ``eps``, the junction
        ``alpha_t = alpha - eps``, the tail lift).
    ac : Aircraft
        The aircraft (geometry, ``U``, ``c``, ``(d eps/d alpha)_inf``).
    aero : Aerodynamics
        Its unsteady elements switch the gust's too; a model without any
        keeps every gust element at its final value except the penetration
        delay ``l_t/U`` (Padé states only), and ``aero.alpha_dot`` lags the
        gust downwash by it like the alpha downwash; ``aero.gust_downwash``
        chooses the unsteady downwash of the gust.

    Returns
    -------
    list of NamedBlock
        The rewired blocks followed by the gust blocks; external input
        ``w_gust``.
    """
    fit = _gust_fit(ac.airframe)
    gust = gust_chain(fit, ac.longitudinal.downwash_gradient, ac.time_base, aero.wing, aero.tail,
                      aero.downwash, aero.downwash_pole, aero.gust_downwash)
    if aero.alpha_dot:  # eps_gust = (d eps/d alpha) w(t - l_t/U)/U
        gust = [b.renamed(inputs={"alpha_gust": "alpha_gust_t"})
                if b.name == "gust_downwash" else b for b in gust]
    superposed = aero.gust_downwash == "superposed"
    return _rewire(blocks, superposed) + gust + gust_junctions(aero.gust_downwash)


def gust_inputs(blocks, ac, aero, gust):
    """The blocks and external inputs of a longitudinal model, with the gust if asked.

    Parameters
    ----------
    blocks : list of NamedBlock
        As for :func:`add_gust`.
    ac : Aircraft
    aero : Aerodynamics
    gust : bool
        Add the gust input (:func:`add_gust`); False returns `blocks` as they
        are, with the input ``elevator`` only (the model is then exactly the
        one without the gust).

    Returns
    -------
    blocks : list of NamedBlock
    inputs : list of str
        ``["elevator"]`` or ``["elevator", "w_gust"]``.
    """
    if not gust:
        return blocks, ["elevator"]
    return add_gust(blocks, ac, aero), ["elevator", GUST_INPUT]
