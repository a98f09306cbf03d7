"""The Dryden filter at a flight condition as a builder: turbulence as the process noise of a fit.

The filter-error estimator drives an unmeasured model input with coloured
noise from a shaping filter whose parameters it estimates
(:class:`~unsteady_ss.ShapingFilter`). For the gust input ``w_gust`` of the
longitudinal models that filter is the Dryden one
(:func:`~unsteady_ss.dryden_filter`, Eq. T5 of :mod:`unsteady_ss.aero._turbulence`)
at the aircraft's true airspeed, with the RMS gust velocity ``sigma_w`` as
its parameter and the scale length ``L_w`` fixed or estimated. Its white
noise has the intensity ``pi`` (Eq. T4), carried as ``noise_intensity``.
"""

from __future__ import annotations

from dataclasses import dataclass

from .._validation import as_choice, as_flag, as_instance, as_positive_scalar
from ..aero import NOISE_INTENSITY, dryden_filter
from ._aircraft import Aircraft

__all__ = ["DrydenFilterBuilder", "GUST_COMPONENTS"]

#: The gust inputs a Dryden filter can drive: the longitudinal models' vertical
#: gust and the lateral models' side gust (the same spectral form, MIL-F-8785C).
GUST_COMPONENTS = ("w_gust", "v_gust")


@dataclass(frozen=True)
class DrydenFilterBuilder:
    """The Dryden gust filter of an aircraft's flight condition, a builder ``params -> filter``.

    Parameters
    ----------
    aircraft : Aircraft
        Its true airspeed sets ``tau = L / U`` (Eq. T2).
    length_scale : float
        Scale length ``L`` [m] (e.g. ``turbulence_scales(...).length_scale``);
        the start value of ``L_w`` if `estimate_length`.
    estimate_length : bool, optional
        Take ``L_w`` as a parameter beside ``sigma_w`` (default False: ``L``
        fixed).
    gust : {"w_gust", "v_gust"}, optional
        The gust input it drives (default the vertical gust of the
        longitudinal models; ``"v_gust"``, the side gust of a
        :class:`~unsteady_ss.LateralModel` built with ``gust=True``, whose
        parameters are then ``sigma_v`` and ``L_v``).

    Attributes
    ----------
    names : tuple of str
        ``("sigma_w",)`` or ``("sigma_w", "L_w")`` (``sigma_v``, ``L_v`` for
        the side gust).
    bounds : dict
        ``{name: (low, high)}``: both ``>= 0`` (a value the filter refuses,
        :func:`~unsteady_ss.dryden_filter`, is a failed step).
    noise_intensity : float
        ``pi``: the filter's white noise has the autocorrelation ``pi
        delta(t)`` (Eq. T4), so that its output variance is ``sigma_w^2``.

    See Also
    --------
    unsteady_ss.dryden_filter : the filter it builds.
    unsteady_ss.ShapingFilter : takes it, for :func:`unsteady_ss.filter_error`.
    unsteady_ss.turbulence_scales : MIL-F-8785C's ``L`` at an altitude.

    Examples
    --------
    >>> import numpy as np, control, unsteady_ss as us
    >>> gust = us.DrydenFilterBuilder(us.navion(), 533.0)
    >>> f = gust({"sigma_w": 2.0})
    >>> f.output_labels, gust.names, round(gust.noise_intensity, 6)
    (['w_gust'], ('sigma_w',), 3.141593)
    >>> x = control.lyap(f.A, gust.noise_intensity * f.B @ f.B.T)   # the output's variance
    >>> round(float(np.sqrt((f.C @ x @ f.C.T)[0, 0])), 9)
    2.0
    >>> shaping = us.ShapingFilter(gust, {"sigma_w": 1.0})   # for filter_error's input_noise
    >>> round(shaping.intensity, 6), shaping.bounds["sigma_w"]
    (3.141593, (0.0, None))
    """

    aircraft: Aircraft
    length_scale: float
    estimate_length: bool = False
    gust: str = "w_gust"

    noise_intensity = NOISE_INTENSITY

    def __post_init__(self):
        as_instance(self.aircraft, "aircraft", Aircraft)
        length = as_positive_scalar(self.length_scale, "length_scale")
        object.__setattr__(self, "length_scale", length)
        object.__setattr__(self, "estimate_length", as_flag(self.estimate_length,
                                                            "estimate_length"))
        as_choice(self.gust, "gust", GUST_COMPONENTS)

    @property
    def names(self):
        """The parameters of a build (tuple of str)."""
        c = self.gust[0]  # the component: w or v
        return (f"sigma_{c}", f"L_{c}") if self.estimate_length else (f"sigma_{c}",)

    @property
    def bounds(self):
        """``{name: (low, high)}`` of :attr:`names` (a new dict)."""
        return {k: (0.0, None) for k in self.names}

    def __call__(self, params):
        """Build the Dryden filter at `params` (``sigma_w`` [m/s], ``L_w`` [m] if estimated).

        Parameters
        ----------
        params : Mapping
            ``{"sigma_w": value}`` (and ``"L_w"``; ``sigma_v``, ``L_v`` of
            the side gust); a value out of range raises (a failed step of
            the estimator).

        Returns
        -------
        control.StateSpace
            :func:`~unsteady_ss.dryden_filter` at the aircraft's airspeed:
            input ``noise``, output `gust` (``w_gust`` or ``v_gust``).

        See Also
        --------
        unsteady_ss.dryden_filter : the filter.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> us.DrydenFilterBuilder(us.navion(), 533.0, True)({"sigma_w": 1.5, "L_w": 300.0}).A[0, 0]
        np.float64(-0.24384)
        """
        sigma, *length = (params[k] for k in self.names)
        return dryden_filter(sigma, length[0] if length else self.length_scale,
                             self.aircraft.condition.airspeed, output=self.gust)
