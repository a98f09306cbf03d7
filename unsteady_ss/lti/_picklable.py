"""A picklable description of ``control.StateSpace``, and pickling through it.

python-control 0.10.2 cannot pickle a ``control.StateSpace``: each one holds
two lambdas (its ``updfcn`` and ``outfcn``), which ``pickle`` refuses. Process
pools (``concurrent.futures.ProcessPoolExecutor``) and Dask send their
arguments and results by pickle, so the package's models, and every result
that holds one, would not cross a process boundary.

:class:`StateSpaceDescription` is the package's own description of a model:
its matrices, time step, system and signal names, and the attributes the
package adds (such as ``time_base``). Importing this module (which
``import unsteady_ss`` does) registers it with the standard library's
:mod:`copyreg`, the registry for pickling classes one does not own, so that
``pickle.dumps(sys)`` of a ``control.StateSpace`` works and
``pickle.loads`` rebuilds it with ``control.ss``. A closed loop of
``control.interconnect`` (a ``control.LinearICSystem``, which also carries
its sub-systems and connection maps) is registered too: its description,
sub-systems and maps travel, and unpickling restores the same class with the
same sub-systems, so that ``pickle`` round-trips a closed loop as well.
"""

from __future__ import annotations

import copyreg
import dataclasses

import control
import numpy as np

from .._frozen import ReadOnlyDict
from .._validation import as_statespace

__all__ = ["StateSpaceDescription"]

# Attributes every control.StateSpace has; any other instance attribute was
# added by its maker (the package adds ``time_base``) and travels along.
_STANDARD_ATTRIBUTES = frozenset(vars(control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]])))


@dataclasses.dataclass(frozen=True, eq=False)
class StateSpaceDescription:
    """Everything that makes a ``control.StateSpace``, in picklable form.

    Attributes
    ----------
    A, B, C, D : ndarray
        The matrices, shapes ``(n, n)``, ``(n, m)``, ``(p, n)``, ``(p, m)``.
    dt : float, bool or None
        Time step (0: continuous).
    name : str
        System name.
    inputs, outputs, states : tuple of str
        Signal names.
    attributes : Mapping[str, object]
        Further instance attributes (e.g. ``time_base``).

    See Also
    --------
    StateSpaceDescription.of : the description of a model.
    StateSpaceDescription.to_statespace : the model described.

    Examples
    --------
    >>> import unsteady_ss as us
    >>> sys = us.JONES_WAGNER.to_statespace(output_name="CL", time_base="half_chords")
    >>> description = us.StateSpaceDescription.of(sys)
    >>> description.states, description.inputs, str(description.attributes["time_base"])
    (('CL_lag1', 'CL_lag2'), ('alpha',), 'half_chords')
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    dt: object
    name: str
    inputs: tuple
    outputs: tuple
    states: tuple
    attributes: ReadOnlyDict

    @classmethod
    def of(cls, sys):
        """Return the description of `sys`.

        Parameters
        ----------
        sys : control.StateSpace
            The model (continuous or discrete).

        Returns
        -------
        StateSpaceDescription
            Copies of its matrices, its names and its added attributes.

        Raises
        ------
        TypeError
            If `sys` is not a ``control.StateSpace``.

        See Also
        --------
        to_statespace : the inverse.

        Examples
        --------
        >>> import pickle, unsteady_ss as us
        >>> sys = us.JONES_WAGNER.to_statespace(output_name="CL", time_base="half_chords")
        >>> back = pickle.loads(pickle.dumps(sys))
        >>> back.state_labels, back.time_base == us.HALF_CHORDS
        (['CL_lag1', 'CL_lag2'], True)
        """
        as_statespace(sys, "sys", continuous=False)
        extra = {k: v for k, v in vars(sys).items() if k not in _STANDARD_ATTRIBUTES}
        return cls(np.array(sys.A), np.array(sys.B), np.array(sys.C), np.array(sys.D), sys.dt,
                   sys.name, tuple(sys.input_labels), tuple(sys.output_labels),
                   tuple(sys.state_labels), ReadOnlyDict(extra))

    def to_statespace(self):
        """Return the ``control.StateSpace`` described.

        Returns
        -------
        control.StateSpace
            A new model with the matrices, names and attributes described.

        See Also
        --------
        of : the inverse.

        Examples
        --------
        >>> import unsteady_ss as us
        >>> sys = us.JONES_WAGNER.to_statespace(output_name="CL", time_base="half_chords")
        >>> back = us.StateSpaceDescription.of(sys).to_statespace()
        >>> back.state_labels, str(back.time_base), bool((back.A == sys.A).all())
        (['CL_lag1', 'CL_lag2'], 'half_chords', True)
        """
        sys = control.ss(self.A, self.B, self.C, self.D, self.dt, inputs=list(self.inputs),
                         outputs=list(self.outputs), states=list(self.states), name=self.name)
        for key, value in self.attributes.items():
            setattr(sys, key, value)
        return sys


def _rebuild(description):
    """Unpickle: the system of a :class:`StateSpaceDescription`."""
    return description.to_statespace()


def _reduce(sys):
    """Pickle a ``control.StateSpace`` through its description."""
    return _rebuild, (StateSpaceDescription.of(sys),)


#: What a ``control.LinearICSystem`` holds beyond its state space (python-control 0.10:
#: ``LinearICSystem.__init__`` copies these from the interconnected system).
_INTERCONNECTION = ("syslist", "syslist_index", "state_offset", "input_offset",
                    "output_offset", "connect_map", "input_map", "output_map", "params",
                    "connection_type")


def _rebuild_interconnection(description, parts):
    """Unpickle a ``control.LinearICSystem``: its state space, sub-systems and maps."""
    plain = description.to_statespace()
    sys = control.LinearICSystem.__new__(control.LinearICSystem)
    control.InputOutputSystem.__init__(sys, name=plain.name, inputs=plain.ninputs,
                                       outputs=plain.noutputs, states=plain.nstates,
                                       dt=plain.dt)
    for key, value in parts.items():
        setattr(sys, key, value)
    control.StateSpace.__init__(sys, plain, name=plain.name, inputs=list(description.inputs),
                                outputs=list(description.outputs),
                                states=list(description.states), params=parts["params"],
                                remove_useless_states=False)
    for key, value in description.attributes.items():
        setattr(sys, key, value)
    return sys


def _reduce_interconnection(sys):
    """Pickle a ``control.LinearICSystem`` through its description and its parts."""
    parts = {key: getattr(sys, key) for key in _INTERCONNECTION}
    extra = set(_INTERCONNECTION) | {"_current_params"}
    description = StateSpaceDescription.of(sys)
    description = dataclasses.replace(description, attributes=ReadOnlyDict(
        {k: v for k, v in description.attributes.items() if k not in extra}))
    return _rebuild_interconnection, (description, parts)


copyreg.pickle(control.StateSpace, _reduce)
copyreg.pickle(control.LinearICSystem, _reduce_interconnection)
