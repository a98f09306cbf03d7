"""The aerodynamic variant of a model: which elements are unsteady, as one frozen value."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from .._validation import as_choice, as_flag
from ..aero import GUST_DOWNWASH_MODELS

__all__ = ["AERODYNAMICS", "Aerodynamics"]


@dataclass(frozen=True)
class Aerodynamics:
    """Which aerodynamic elements of Eq. 12-17 a model keeps unsteady.

    The paper's two models are the presets :attr:`UNSTEADY` (every element
    with its lag states) and :attr:`QUASISTEADY` (every indicial function at
    its final value); :attr:`QUASISTEADY_ALPHA_DOT` is the textbook
    quasi-steady model with the downwash lagging by the tail's transport
    time ``l_t/U`` (the alpha-dot derivatives). Any other combination is a
    value of its own, e.g. ``Aerodynamics(wing=False)``: the unsteady model
    with the wing's lift at its final value. Wherever a model is built, the
    presets' names (``"unsteady"``, ``"quasisteady"``,
    ``"quasisteady_alpha_dot"``) are accepted for them.

    Parameters
    ----------
    wing : bool, optional
        The wing's lift lags (Eq. 12); default True.
    tail : bool, optional
        The tail's lift lags (Eq. 14/15); default True.
    downwash : bool, optional
        The downwash at the tail lags (Eq. 13/16); default True.
    downwash_pole : bool, optional
        Keep the Ei term (the pole of Eq. 16) in the unsteady downwash
        (default: as `downwash`). Without it the remaining lag ``1 - g
        e^{-h s}`` was fitted with the pole present, so the early downwash
        is no consistent model: use it to see the pole's share.
    alpha_dot : bool, optional
        The quasi-steady downwash lags by ``l_t/U`` (the alpha-dot
        derivatives of :func:`~unsteady_ss.alpha_dot_derivatives`); only
        with ``downwash=False``. Default False.
    gust_downwash : {"ring", "superposed"}, optional
        The unsteady downwash of the gust at the tail (gust models only;
        :data:`~unsteady_ss.aero.GUST_DOWNWASH_MODELS`). ``"ring"``
        (default, the presets): the one-vortex ring of Eq. 3-6 with the
        whole growing gust circulation in its first shed vortex.
        ``"superposed"``: Eq. 13 superposed over the gust's effective angle
        of attack, as Eq. 9 superposes it over alpha (each increment of
        circulation shed when it grows): the downwash is the alpha
        downwash's own operator of ``alpha + alpha_g_w``. Only with
        ``downwash=True``. A model without the gust input is the same with
        either.

    Raises
    ------
    TypeError
        For a switch that is not a bool.
    ValueError
        For ``downwash_pole=True`` without the unsteady downwash, or
        ``alpha_dot=True`` with it (the two would model the downwash lag twice),
        `gust_downwash` not one of the models, or ``"superposed"`` without
        the unsteady downwash (it is Eq. 13's).

    See Also
    --------
    unsteady_ss.LongitudinalModel

    Examples
    --------
    >>> import unsteady_ss as us
    >>> us.Aerodynamics.UNSTEADY.name, us.Aerodynamics(wing=False).name
    ('unsteady', 'unsteady (tail, downwash)')
    >>> us.Aerodynamics.of("quasisteady") is us.Aerodynamics.QUASISTEADY
    True
    >>> us.Aerodynamics(gust_downwash="superposed").name
    'unsteady (wing, tail, downwash; gust downwash superposed)'
    """

    wing: bool = True
    tail: bool = True
    downwash: bool = True
    downwash_pole: bool | None = None
    alpha_dot: bool = False
    gust_downwash: str = "ring"

    #: The paper's unsteady model: every element with its lag states.
    UNSTEADY: ClassVar[Aerodynamics]
    #: The paper's quasi-steady model: every indicial function at its final value.
    QUASISTEADY: ClassVar[Aerodynamics]
    #: The textbook quasi-steady model with the alpha-dot derivatives (``alpha_dot=True``).
    QUASISTEADY_ALPHA_DOT: ClassVar[Aerodynamics]

    def __post_init__(self):
        if self.downwash_pole is None:  # as the downwash (checked next)
            object.__setattr__(self, "downwash_pole", self.downwash)
        for key in ("wing", "tail", "downwash", "downwash_pole", "alpha_dot"):
            object.__setattr__(self, key, as_flag(getattr(self, key), key))
        if self.downwash_pole and not self.downwash:
            raise ValueError("downwash_pole=True needs the unsteady downwash (downwash=True): "
                             "the pole is the Ei term of Eq. 16")
        as_choice(self.gust_downwash, "gust_downwash", GUST_DOWNWASH_MODELS)
        if self.gust_downwash == "superposed" and not self.downwash:
            raise ValueError("gust_downwash='superposed' needs the unsteady downwash "
                             "(downwash=True): it superposes Eq. 13 over the gust's angle")
        if self.alpha_dot and self.downwash:
            raise ValueError("alpha_dot=True needs downwash=False: the alpha-dot terms are the "
                             "quasi-steady downwash's lag, which the unsteady downwash models "
                             "already")

    @classmethod
    def of(cls, value, name="aerodynamics"):
        """Return `value` as an :class:`Aerodynamics`: itself, or the preset it names.

        Parameters
        ----------
        value : Aerodynamics or str
            A value, or a preset's name (:data:`AERODYNAMICS`).
        name : str
            The argument's name, for the message.

        Returns
        -------
        Aerodynamics

        Raises
        ------
        ValueError
            For anything else (the message lists the presets' names).

        See Also
        --------
        unsteady_ss.LongitudinalModel : takes either form.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> us.Aerodynamics.of("quasisteady_alpha_dot").alpha_dot
        True
        >>> us.Aerodynamics.of(us.Aerodynamics(tail=False)).unsteady_elements
        ('wing', 'downwash')
        """
        if isinstance(value, cls):
            return value
        if isinstance(value, str) and value in _PRESETS:
            return _PRESETS[value]
        allowed = ", ".join(repr(k) for k in _PRESETS)
        raise ValueError(f"{name} must be an Aerodynamics or one of {allowed}; got {value!r}")

    @property
    def unsteady_elements(self):
        """The unsteady elements among wing, tail and downwash (tuple of str)."""
        return tuple(k for k in ("wing", "tail", "downwash") if getattr(self, k))

    @property
    def is_quasisteady(self):
        """True when no element lags: every indicial function at its final value."""
        return not self.unsteady_elements

    @property
    def name(self):
        """A preset's name, or ``"unsteady (<elements>)"`` naming the unsteady ones."""
        for key, preset in _PRESETS.items():
            if preset == self:
                return key
        parts = list(self.unsteady_elements)
        if self.downwash and not self.downwash_pole:
            parts[-1] = "downwash without pole"
        gust = "; gust downwash superposed" if self.gust_downwash == "superposed" else ""
        return f"unsteady ({', '.join(parts)}{gust})"

    def __str__(self):
        return self.name


Aerodynamics.UNSTEADY = Aerodynamics()
Aerodynamics.QUASISTEADY = Aerodynamics(wing=False, tail=False, downwash=False)
Aerodynamics.QUASISTEADY_ALPHA_DOT = Aerodynamics(wing=False, tail=False, downwash=False,
                                                  alpha_dot=True)
_PRESETS = {"unsteady": Aerodynamics.UNSTEADY, "quasisteady": Aerodynamics.QUASISTEADY,
            "quasisteady_alpha_dot": Aerodynamics.QUASISTEADY_ALPHA_DOT}
#: The presets' names, in the order the comparisons list them.
AERODYNAMICS = tuple(_PRESETS)
