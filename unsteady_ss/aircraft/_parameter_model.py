"""Any aircraft parameter by name: a builder ``params -> control.StateSpace``.

:class:`ParameterModel` joins a longitudinal model (:func:`longitudinal_model`,
Eq. 18-28) to the output-error estimator
(:func:`unsteady_ss.output_error`): it turns a dict of parameter values into
the model, so that any of them can be estimated.

Names it accepts
----------------
* every numeric field of :class:`~unsteady_ss.aircraft.Aircraft` by its
  field name (``"wing_lift_slope"``, ``"cm_alpha"``, ``"mass"``, ...; not
  ``altitude``, a record of where the density came from: estimate
  ``density``, which then drops the altitude, since a density off the
  standard atmosphere's would be refused there); not ``lift_coefficient``,
  the trim value ``m g/(q S)``, which follows the parameters of
  :data:`TRIM_FIELDS` (mass, gravity, density, airspeed, wing area);
* the Table 1 names of the paper (Wells & Queijo 1978) as aliases:
  ``CLa_t``, ``Cmq``, ``Czde``, ``Cmde`` (:data:`TABLE1_ALIASES`);
* for the unsteady model, the constants of the lag models, Eq. 15-16:
  ``a``, ``b`` (tail lift ``1 - a e^{-b s}``), ``f`` (strength of the
  downwash pole) and ``g``, ``h`` (downwash lag ``1 - g e^{-h s}``); rates
  per wing half-chord travelled (Eq. 11). They replace the constants of the
  :class:`AerodynamicFits` the model is built with (no refit).

Geometry
--------
The fields that change the wing-tail geometry of Eq. 12-16
(:data:`GEOMETRY_FIELDS`: areas, span, chord, tail aspect ratio, tail arm,
``x0``, ``wake_speed_ratio``) change the unsteady model's fits. With
``refit=False`` (the default) the unsteady model refuses them with a
ValueError naming the parameter (the start of :func:`output_error` then
reports it); with ``refit=True`` each build refits the indicial functions
(:func:`fit_aerodynamics`, about 0.25 s a build), which is right but slow,
and the fitted constants are smooth in the geometry only to the fits'
tolerances, so that the forward-difference matrix derivatives of the
sensitivity equations are approximate there. The quasi-steady model has no
fits and takes every field. Lift slopes and derivatives never need a refit.

Bounds
------
:attr:`ParameterModel.bounds` maps every accepted name to the physical
range of :data:`~unsteady_ss.aircraft._aircraft.PLAUSIBLE_RANGES` (positive
lift slopes and mass, ``0 <= d eps/d alpha < 1``, ...), with the rates
``b`` and ``h`` positive and ``a``, ``f``, ``g`` open, in the form
``output_error(bounds=...)`` takes (``(low, high)``, None for an open
side); :meth:`ParameterModel.bounds_for` gives those of the estimated names
only.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from .._validation import as_choice, as_flag
from ._aircraft import PLAUSIBLE_RANGES, Aircraft
from ._longitudinal import AERODYNAMICS, check_fits, fit_aerodynamics, longitudinal_model

__all__ = [
    "DERIVED_FIELDS",
    "GEOMETRY_FIELDS",
    "LAG_CONSTANTS",
    "LAG_CONSTANT_BOUNDS",
    "PARAMETER_FIELDS",
    "ParameterModel",
    "TABLE1_ALIASES",
    "TRIM_FIELDS",
]

#: The paper's Table 1 names (Wells & Queijo 1978) -> Aircraft field.
TABLE1_ALIASES = {"CLa_t": "tail_lift_slope", "Cmq": "cm_q", "Czde": "cz_delta_e",
                  "Cmde": "cm_delta_e"}
#: Fields that are not free parameters: ``lift_coefficient`` is the trim
#: value ``m g/(q S)`` that the aircraft checks (estimate mass or density).
DERIVED_FIELDS = ("lift_coefficient",)
#: The fields of the level-flight lift coefficient ``m g/(q S)``, ``q = rho
#: U^2/2``: when a parameter changes one of them, a nonzero
#: ``lift_coefficient`` follows it (same ratio to ``m g/(q S)`` as the
#: aircraft's), so that the model stays linearised about trimmed flight.
TRIM_FIELDS = ("mass", "gravity", "density", "airspeed", "wing_area")
#: Every Aircraft field a parameter can be (numeric; ``altitude`` and the
#: derived fields excluded).
PARAMETER_FIELDS = tuple(k for k in PLAUSIBLE_RANGES if k not in DERIVED_FIELDS)
#: Fields that change the wing-tail geometry (Eq. 12-16), hence the fits.
GEOMETRY_FIELDS = ("wing_area", "wing_span", "wing_chord", "tail_area", "tail_aspect_ratio",
                   "tail_arm", "x0", "wake_speed_ratio")
#: The constants of the lag models (Eq. 15-16), unsteady model only.
LAG_CONSTANTS = ("a", "b", "f", "g", "h")
#: Their bounds: the rates b and h (Eq. 15-16) decay, so they are positive;
#: the amplitudes are open.
LAG_CONSTANT_BOUNDS = {"a": (None, None), "b": (0.0, None), "f": (None, None),
                       "g": (None, None), "h": (0.0, None)}


@dataclass(frozen=True)
class ParameterModel:
    """Picklable builder ``params -> control.StateSpace`` of any aircraft parameter.

    Parameters
    ----------
    aircraft : Aircraft
        The values of every parameter not in ``params``.
    aerodynamics : {"unsteady", "quasisteady", "quasisteady_alpha_dot"}
        The model (:func:`longitudinal_model`).
    fits : AerodynamicFits or None
        The unsteady model's fits (made once here when None); their
        constants ``a, b, f, g, h`` are the defaults of those parameters.
    refit : bool
        Unsteady model: refit the indicial functions at each build whose
        parameters change the geometry (:data:`GEOMETRY_FIELDS`); default
        False: such parameters are refused.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> model = us.ParameterModel(us.navion(), "quasisteady")
    >>> sys = model({"Cmq": -20.0, "cm_alpha": -0.1})
    >>> model.bounds["wing_lift_slope"]
    (0.0, 9.42477796076938)
    """

    aircraft: Aircraft
    aerodynamics: str
    fits: object = None
    refit: bool = False

    def __post_init__(self):
        if not isinstance(self.aircraft, Aircraft):
            raise TypeError(f"aircraft must be an Aircraft; got {type(self.aircraft).__name__}")
        as_choice(self.aerodynamics, "aerodynamics", AERODYNAMICS)
        object.__setattr__(self, "refit", as_flag(self.refit, "refit"))
        check_fits(self.aircraft, self.fits)  # type, and the aircraft's geometry
        if self.aerodynamics == "unsteady" and self.fits is None:
            object.__setattr__(self, "fits", fit_aerodynamics(self.aircraft))

    @property
    def names(self):
        """Every parameter name this model accepts (tuple of str)."""
        lag = LAG_CONSTANTS if self.aerodynamics == "unsteady" else ()
        return PARAMETER_FIELDS + tuple(TABLE1_ALIASES) + lag

    @property
    def bounds(self):
        """``{name: (low, high)}`` for every accepted name (a new dict; None: open)."""
        out = {k: PLAUSIBLE_RANGES[k] for k in PARAMETER_FIELDS}
        out.update({k: PLAUSIBLE_RANGES[f] for k, f in TABLE1_ALIASES.items()})
        if self.aerodynamics == "unsteady":
            out.update(LAG_CONSTANT_BOUNDS)
        return out

    def bounds_for(self, names):
        """The :attr:`bounds` of the parameters `names` (for ``output_error(bounds=...)``).

        Parameters
        ----------
        names : iterable of str
            Accepted parameter names (e.g. the keys of ``initial``).

        Returns
        -------
        dict
        """
        names = self._checked(names)
        every = self.bounds
        return {k: every[k] for k in names}

    def values(self, names=None):
        """The model's own values of the parameters `names` (default: all).

        Parameters
        ----------
        names : iterable of str, optional

        Returns
        -------
        dict
            ``{name: value}``, from the aircraft and (lag constants) the fits.
        """
        names = self.names if names is None else self._checked(names)
        lag = {} if self.fits is None else self.fits.constants.as_dict()
        return {k: lag[k] if k in LAG_CONSTANTS
                else float(getattr(self.aircraft, TABLE1_ALIASES.get(k, k))) for k in names}

    def _checked(self, names):
        if isinstance(names, (str, bytes)) or not hasattr(names, "__iter__"):
            raise TypeError(f"names must be an iterable of parameter names; got {names!r}")
        names = list(names)
        unknown = [k for k in names if k not in self.names]
        if unknown:
            lag = "" if self.aerodynamics == "unsteady" else (
                "; the lag constants a, b, f, g, h belong to the unsteady model only")
            raise ValueError(f"unknown parameters {unknown}: expected Aircraft fields "
                             f"{list(PARAMETER_FIELDS)}, the Table 1 names "
                             f"{list(TABLE1_ALIASES)}{lag}")
        return names

    def __call__(self, params):
        """The model at `params` (``{name: value}``; the others as in the aircraft).

        A nonzero ``lift_coefficient`` keeps its ratio to the level-flight
        ``m g/(q S)`` when `params` change one of :data:`TRIM_FIELDS`.

        Parameters
        ----------
        params : dict

        Returns
        -------
        control.StateSpace
        """
        if not isinstance(params, dict):
            raise TypeError(f"params must be a dict of parameter name -> value; got "
                            f"{type(params).__name__}")
        self._checked(params)
        fields, given_as = {}, {}
        for key, value in params.items():
            field = TABLE1_ALIASES.get(key, key)
            if field in given_as:
                raise ValueError(f"params gives {field!r} twice (as {given_as[field]!r} and "
                                 f"{key!r})")
            given_as[field] = key
            if key not in LAG_CONSTANTS:
                fields[field] = value
        if "density" in fields:  # a density off the ISA's is refused at a recorded altitude
            fields["altitude"] = None
        aircraft = self._trimmed(fields)
        if self.aerodynamics != "unsteady":  # no lag states: nothing to refit or replace
            return longitudinal_model(aircraft, self.aerodynamics)
        return longitudinal_model(aircraft, "unsteady", fits=self._fits(aircraft, params))

    def _trimmed(self, fields):
        """The aircraft with `fields` changed, its trim lift following :data:`TRIM_FIELDS`."""
        base = self.aircraft
        if base.lift_coefficient == 0.0 or not any(k in fields for k in TRIM_FIELDS):
            return base.replace(**fields)
        free = base.replace(**fields, lift_coefficient=0.0)  # every field validated
        lift = base.lift_coefficient / base.trim_lift_coefficient * free.trim_lift_coefficient
        low, high = PLAUSIBLE_RANGES["lift_coefficient"]
        if not low <= lift <= high:
            changed = {k: fields[k] for k in TRIM_FIELDS if k in fields}
            raise ValueError(f"params {changed} give the trim lift coefficient m g/(q S) = "
                             f"{lift!r}, outside [{low:g}, {high:g}] (no aircraft flies level "
                             "there)")
        return free.replace(lift_coefficient=lift)

    def _fits(self, aircraft, params):
        """The fits of `aircraft` (refitted if its geometry changed), lag constants replaced."""
        fits = self.fits
        moved = [k for k in params if k in GEOMETRY_FIELDS
                 and params[k] != getattr(self.aircraft, k)]
        if moved and not self.refit:
            raise ValueError(
                f"parameters {moved} change the wing-tail geometry, hence the unsteady fits: "
                "use ParameterModel(..., refit=True) (refits at each build), or estimate them "
                "with the quasi-steady model")
        if moved:
            fits = fit_aerodynamics(aircraft)
        lag = {k: v for k, v in params.items() if k in LAG_CONSTANTS}
        if lag:  # Eq. 15-16 with the given constants
            fits = dataclasses.replace(fits, constants=dataclasses.replace(fits.constants, **lag))
        return fits
