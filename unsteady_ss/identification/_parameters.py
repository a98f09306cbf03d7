"""The estimator's parameter vector: what sits where, its bounds and labels.

:func:`~unsteady_ss.identification.output_error` works on one vector: the
system parameters (the builder's, in the order of ``initial``), the
constants of the state equations shared by all manoeuvres (when estimated,
``Nuisance(state_bias=True)``), then for each manoeuvre its initial state (when
estimated), its own state-equation constants (``state_bias="per_manoeuvre"``)
and its output biases (when estimated).

Names of the entries (:attr:`ParameterLayout.labels`), one convention for
every kind: ``x0[state]``, ``state_bias[state]`` and ``bias[output]``, with
`` of manoeuvre j`` appended for an entry of manoeuvre ``j``; a shared
state-equation constant is ``state_bias[state]``. :class:`ParameterLayout` packs and unpacks that
vector, gives the bounds of the whole vector (the Gauss-Newton step is
projected on them), names its entries and places each manoeuvre's output
sensitivities in the columns of the whole vector.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from .._validation import as_finite_scalar, as_instance, as_names, as_sequence

__all__ = ["STATE_BIAS_CHOICES", "ParameterLayout", "bias_outputs", "nuisance_layout",
           "checked_parameter_names", "parse_bounds", "refuse_clashes", "state_bias_states"]

#: The string value of ``state_bias`` for one set of constants per manoeuvre
#: (``True``: one set shared by all manoeuvres).
STATE_BIAS_CHOICES = ("per_manoeuvre",)


def checked_parameter_names(builder, initial, name="initial"):
    """The parameters of `initial` (a nonempty dict of name -> start value; the argument `name`)
    for `builder` (a callable params -> model), in order: the one check of the two arguments of
    the estimators and the input design."""
    as_instance(builder, "builder", Callable, "callable (params -> model)")
    as_instance(initial, name, Mapping, "a nonempty dict of parameter name -> value",
                nonempty=True)  # a result's read-only params too
    return list(as_names(initial, f"{name} (its parameter names)"))


def parse_bounds(names, bounds, name="bounds"):
    """Lower and upper bounds of the system parameters.

    Parameters
    ----------
    names : list of str
        The system parameters, in order.
    bounds : dict or None
        ``{name: (low, high)}``; ``None`` for an open side.
    name : str
        The argument's name in the messages (``"builder.bounds"`` for the
        builder's own).

    Returns
    -------
    low, high : ndarray, shape (len(names),)
        ``-inf`` / ``inf`` where open.

    Raises
    ------
    ValueError
        For an unknown name, a non-finite bound or ``low >= high``.
    TypeError
        If `bounds` is not a dict or a bound is not a pair.
    """
    low = np.full(len(names), -np.inf)
    high = np.full(len(names), np.inf)
    bounds = {} if bounds is None else as_instance(bounds, name, dict, "a dict {name: (low, high)}")
    for key, pair in bounds.items():
        if key not in names:
            raise ValueError(f"{name} names an unknown parameter {key!r}; parameters are {names}")
        lo, hi = as_sequence(pair, f"{name}[{key!r}]", "a pair (low, high)", length=2)
        i = names.index(key)
        low[i] = -np.inf if lo is None else as_finite_scalar(lo, f"{name}[{key!r}]")
        high[i] = np.inf if hi is None else as_finite_scalar(hi, f"{name}[{key!r}]")
        if low[i] >= high[i]:
            raise ValueError(f"{name}[{key!r}] must have low < high (to fix a parameter, leave "
                             f"it out of initial); got ({float(low[i])!r}, {float(high[i])!r})")
    return low, high


def refuse_clashes(labels, own, argument):
    """Refuse parameters `own` (named by `argument`) named like another entry of `labels`.

    Results are keyed by these names (a parameter ``"x0[alpha] of manoeuvre
    0"`` would merge with the estimated initial state): the labels the
    estimators create, :attr:`ParameterLayout.labels` and the filter-error
    method's ``F[state]`` and ``R[output]``, are reserved.

    Parameters
    ----------
    labels : sequence of str
        Every entry of the vector, `own` among them.
    own : sequence of str
        The entries the caller named.
    argument : str
        The argument that named them, for the message.

    Raises
    ------
    ValueError
        Naming `argument` and the clashing names.
    """
    others = list(labels)
    for name in own:
        others.remove(name)
    clash = sorted(set(own) & set(others))
    if clash:
        raise ValueError(f"{argument} names the parameters {clash}, which are also the names of "
                         "entries the estimator adds (state-equation constants, initial states, "
                         "output biases, process or measurement noise; results are keyed by "
                         "name): rename them")


def bias_outputs(output_bias, outputs):
    """The outputs whose constant bias is estimated.

    Parameters
    ----------
    output_bias : bool or tuple of str
        ``True``: every output; ``False``: none; or the outputs named (as
        :class:`~unsteady_ss.identification.Nuisance` holds it).
    outputs : list of str
        The outputs used in the likelihood.

    Returns
    -------
    list of str

    Raises
    ------
    ValueError
        If a named output is not used.
    """
    if isinstance(output_bias, bool):
        return list(outputs) if output_bias else []
    return list(as_names(output_bias, "estimate: output_bias (outputs used)", tuple(outputs)))


def state_bias_states(state_bias, states):
    """The states whose equation gets an estimated constant, and whether it is shared.

    Parameters
    ----------
    state_bias : bool, "per_manoeuvre" or tuple of str
        ``False``: none; ``True``: every state, one constant shared by all
        manoeuvres; ``"per_manoeuvre"``: every state, one set per manoeuvre;
        state names: those states, shared (as
        :class:`~unsteady_ss.identification.Nuisance` holds it).
    states : sequence of str
        The model's states.

    Returns
    -------
    chosen : list of str
    shared : bool

    Raises
    ------
    ValueError
        If a named state is not one of the model's.
    """
    states = list(states)
    if isinstance(state_bias, bool):
        return (states if state_bias else []), True
    if isinstance(state_bias, str):  # "per_manoeuvre"
        return states, False
    return list(as_names(state_bias, "estimate: state_bias (states of the model)", states)), True


@dataclass(frozen=True, eq=False)
class ParameterLayout:
    """Layout of the estimated vector: system | shared constants | per manoeuvre x0, biases.

    Parameters
    ----------
    names : sequence of str
        System parameters, in order.
    outputs : sequence of str
        The outputs in the likelihood, in order.
    n_manoeuvres : int
        Manoeuvres estimated together.
    initial_states : sequence of str
        Labels of the states whose initial values are estimated for every
        manoeuvre (all the model's states, or none).
    bias_outputs : sequence of str
        Outputs with an estimated constant bias in every manoeuvre.
    low, high : array_like, shape (len(names),), optional
        Bounds of the system parameters (default open); the initial states
        and biases are never bounded.
    state_biases : sequence of str
        States whose equation has an estimated constant ``b`` (``x' = A x +
        B u + b``).
    state_bias_shared : bool
        One set of those constants for all manoeuvres (True) or one per
        manoeuvre.
    """

    names: tuple
    outputs: tuple
    n_manoeuvres: int
    initial_states: tuple = ()
    bias_outputs: tuple = ()
    low: np.ndarray | None = None
    high: np.ndarray | None = None
    state_biases: tuple = ()
    state_bias_shared: bool = True

    def __post_init__(self):
        for what in ("names", "outputs", "initial_states", "bias_outputs", "state_biases"):
            object.__setattr__(self, what, tuple(getattr(self, what)))
        n_model = len(self.names)
        for what, default in (("low", -np.inf), ("high", np.inf)):
            given = getattr(self, what)  # one per parameter (parse_bounds), trusted
            bound = np.full(n_model, default) if given is None else np.array(given, float)
            object.__setattr__(self, what, bound)
        open_ = np.full(self.n_total - n_model, np.inf)
        object.__setattr__(self, "_sb_index", self._state_bias_index())
        object.__setattr__(self, "_lower", np.concatenate([self.low, -open_]))
        object.__setattr__(self, "_upper", np.concatenate([self.high, open_]))
        object.__setattr__(self, "_bias_index", [self.outputs.index(k) for k in self.bias_outputs])

    @property
    def n_model(self):
        """Number of system parameters."""
        return len(self.names)

    @property
    def n_x0(self):
        """Estimated initial states per manoeuvre."""
        return len(self.initial_states)

    @property
    def n_bias(self):
        """Estimated biases per manoeuvre."""
        return len(self.bias_outputs)

    @property
    def n_sb(self):
        """Estimated state-equation constants (per manoeuvre when not shared)."""
        return len(self.state_biases)

    @property
    def n_head(self):
        """Entries before the first manoeuvre's own: the system parameters, shared constants."""
        return self.n_model + (self.n_sb if self.state_bias_shared else 0)

    @property
    def n_own(self):
        """Entries of each manoeuvre: initial state, own constants, output biases."""
        return self.n_x0 + (0 if self.state_bias_shared else self.n_sb) + self.n_bias

    @property
    def n_total(self):
        """Length of the whole vector."""
        return self.n_head + self.n_manoeuvres * self.n_own

    def _state_bias_index(self):
        """Per manoeuvre, the indices of its state-equation constants in the vector."""
        if self.state_bias_shared:
            return [list(range(self.n_model, self.n_head))] * self.n_manoeuvres
        return [list(range(self.offset(j) + self.n_x0, self.offset(j) + self.n_x0 + self.n_sb))
                for j in range(self.n_manoeuvres)]

    @property
    def reported(self):
        """Indices of the entries reported by name in a result: system parameters, constants."""
        if self.state_bias_shared:
            return list(range(self.n_head))
        return list(range(self.n_model)) + [i for idx in self._sb_index for i in idx]

    @property
    def lower(self):
        """Lower bounds of the whole vector."""
        return self._lower

    @property
    def upper(self):
        """Upper bounds of the whole vector."""
        return self._upper

    @property
    def labels(self):
        """A name for every entry of the vector (list of str)."""
        labels = list(self.names)
        if self.state_bias_shared:
            labels += [f"state_bias[{s}]" for s in self.state_biases]
        for j in range(self.n_manoeuvres):
            labels += [f"x0[{s}] of manoeuvre {j}" for s in self.initial_states]
            if not self.state_bias_shared:
                labels += [f"state_bias[{s}] of manoeuvre {j}" for s in self.state_biases]
            labels += [f"bias[{k}] of manoeuvre {j}" for k in self.bias_outputs]
        return labels

    def offset(self, j):
        """Index of manoeuvre `j`'s first own entry (initial state, constant or bias)."""
        return self.n_head + j * self.n_own

    def _bias_start(self, j):
        """Index of manoeuvre `j`'s first output bias."""
        return self.offset(j) + self.n_own - self.n_bias

    def pack(self, theta, initial_states=None, biases=None):
        """The whole vector from its parts (initial states and biases default to 0).

        Parameters
        ----------
        theta : array_like, shape (n_model,)
            System parameters.
        initial_states : sequence of array_like (n_x0,), optional
            One per manoeuvre.
        biases : sequence of array_like (n_bias,), optional
            One per manoeuvre, in the order of `bias_outputs`.
        """
        vec = np.concatenate([np.asarray(theta, float), np.zeros(self.n_total - self.n_model)])
        for j in range(self.n_manoeuvres):
            base = self.offset(j)
            if initial_states is not None:
                vec[base:base + self.n_x0] = initial_states[j]
            if biases is not None:
                vec[self._bias_start(j):self._bias_start(j) + self.n_bias] = biases[j]
        return vec

    def system(self, vec):
        """The system parameters of `vec` (a view)."""
        return vec[:self.n_model]

    def unpack(self, vec, j):
        """Manoeuvre `j`'s initial state (None if not estimated) and bias on every output.

        Returns
        -------
        x0 : ndarray (n_x0,) or None
            A view of `vec`.
        bias : ndarray (len(outputs),)
            Zero on the outputs without an estimated bias.
        """
        base = self.offset(j)
        x0 = vec[base:base + self.n_x0] if self.n_x0 else None
        bias = np.zeros(len(self.outputs))
        bias[self._bias_index] = vec[self._bias_start(j):self._bias_start(j) + self.n_bias]
        return x0, bias

    def state_bias_values(self, vec, j):
        """Manoeuvre `j`'s state-equation constants (order of `state_biases`)."""
        return vec[self._sb_index[j]]

    def embed(self, j, sensitivities, n_samples):
        """Manoeuvre `j`'s output sensitivities in the columns of the whole vector.

        Parameters
        ----------
        j : int
            The manoeuvre.
        sensitivities : sequence of ndarray (n_samples, len(outputs))
            ``dy/dtheta_i`` for the system parameters, then ``dy/db_i`` for
            the state-equation constants, then ``dy/dx0_i`` for the estimated
            initial states.
        n_samples : int
            Samples of the manoeuvre.

        Returns
        -------
        ndarray, shape (n_samples, len(outputs), n_total)
            Zero for the other manoeuvres' entries; a bias moves its own
            output one for one.
        """
        big = np.zeros((n_samples, len(self.outputs), self.n_total))
        for i in range(self.n_model):
            big[:, :, i] = sensitivities[i]
        for i, col in enumerate(self._sb_index[j]):
            big[:, :, col] = sensitivities[self.n_model + i]
        base = self.offset(j)
        for i in range(self.n_x0):
            big[:, :, base + i] = sensitivities[self.n_model + self.n_sb + i]
        for i, o in enumerate(self._bias_index):
            big[:, o, self._bias_start(j) + i] = 1.0
        return big

    def params(self, vec):
        """The system parameters of `vec` by name (floats)."""
        return dict(zip(self.names, self.system(vec).tolist(), strict=True))

    def reported_params(self, vec):
        """The entries of `vec` reported by name (:attr:`reported`), by label (floats)."""
        labels = self.labels
        return {labels[i]: float(vec[i]) for i in self.reported}

    def state_bias_estimates(self, vec):
        """The state-equation constants ``{state: value}`` (a list per manoeuvre if not shared).

        None if none are estimated.
        """
        if not self.n_sb:
            return None
        per = [dict(zip(self.state_biases, self.state_bias_values(vec, j).tolist(), strict=True))
               for j in range(self.n_manoeuvres)]
        return per[0] if self.state_bias_shared else per

    def initial_state_estimates(self, vec):
        """Each manoeuvre's initial state (list of ndarray), or None if not estimated."""
        if not self.n_x0:
            return None
        return [self.unpack(vec, j)[0] for j in range(self.n_manoeuvres)]

    def bias_estimates(self, vec):
        """Each manoeuvre's biases ``{output: bias}``, or None if not estimated."""
        if not self.n_bias:
            return None
        return [{k: float(self.unpack(vec, j)[1][self.outputs.index(k)]) for k in self.bias_outputs}
                for j in range(self.n_manoeuvres)]


def nuisance_layout(names, outputs, n_manoeuvres, estimate, states, low, high):
    """The layout of the system parameters and what `estimate` (a ``Nuisance``) adds.

    Parameters
    ----------
    names, outputs, n_manoeuvres, low, high
        As for :class:`ParameterLayout`.
    estimate : Nuisance
        Its initial states (of all `states`), output biases and
        state-equation constants.
    states : sequence of str
        The model's states.

    Returns
    -------
    ParameterLayout
    """
    biased, shared = state_bias_states(estimate.state_bias, states)
    return ParameterLayout(names, outputs, n_manoeuvres,
                           initial_states=tuple(states) if estimate.initial_state else (),
                           bias_outputs=bias_outputs(estimate.output_bias, outputs),
                           low=low, high=high, state_biases=biased, state_bias_shared=shared)
