"""Named-signal building blocks: gains, summing junctions, interconnection.

Every model of the package is a ``control.StateSpace`` whose states, inputs
and outputs are named; larger models are built from named blocks by
:func:`connect_blocks`, which keeps the blocks' own state names. Signal names
follow one convention everywhere (see the README, "Signal names"):
``CL_w``, ``CL_t`` for the wing and tail lift, ``eps`` for the downwash,
``alpha_t`` for the tail's angle of attack, lag states ``<output>_lag<i>``.

The model builders of the layers above work in :class:`NamedBlock` records
(the matrices and the names, no checks) and make one ``control.StateSpace``
at the end (:meth:`NamedBlock.to_statespace`): a python-control system costs
about 35 us to make, and a model of a dozen blocks made each block, and the
interconnection, as one. The public functions here check their arguments
and build the same blocks.
"""

from __future__ import annotations

import functools
from typing import NamedTuple

import control
import numpy as np

from .._timebase import TIME_BASE_ATTRIBUTE, TimeBase, mark_time_base, time_base_of
from .._validation import as_finite_scalar, as_instance, as_names, as_sequence, as_statespace

__all__ = ["NamedBlock", "connect_blocks", "connect_named", "gain_block", "signal_name",
           "summing_block"]

#: Connection structures (block names and signals) kept by :func:`connect_named`:
#: a model's builds share one.
CONNECTION_CACHE_SIZE = 256
# The empty A, B, C of the static blocks (no states; shared, read-only).
_EMPTY, _EMPTY_COLUMN = np.zeros((0, 0)), np.zeros((1, 0))
_EMPTY_ROWS = tuple(np.zeros((0, m)) for m in range(8))
for _matrix in (_EMPTY, _EMPTY_COLUMN, *_EMPTY_ROWS):
    _matrix.flags.writeable = False

class NamedBlock(NamedTuple):
    """A named linear block ``x' = A x + B u``, ``y = C x + D u``, unchecked (a kernel's record).

    What the model builders pass between them in place of a
    ``control.StateSpace``: the same matrices and names, made without
    python-control's checks and signal processing. Whoever makes one
    trusts its parts (2-D float arrays of matching shapes, distinct
    names); :meth:`to_statespace` makes the checked system.

    Parameters
    ----------
    A, B, C, D : ndarray
        ``(n, n)``, ``(n, m)``, ``(p, n)``, ``(p, m)``.
    state_labels, input_labels, output_labels : tuple of str
        ``n``, ``m`` and ``p`` names.
    name : str or None
        The system name (None: python-control names it).
    time_base : TimeBase or None
        The time base its rates are in (None: a static block, any).

    See Also
    --------
    connect_named : connects such blocks.
    connect_blocks : the same for ``control.StateSpace`` blocks, checked.

    Examples
    --------
    >>> from unsteady_ss.lti import NamedBlock
    >>> gain = NamedBlock.gain(2.0, "alpha", "CL", "lift")
    >>> sys = gain.to_statespace()
    >>> sys.D, sys.input_labels, sys.name
    (array([[2.]]), ['alpha'], 'lift')
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    state_labels: tuple
    input_labels: tuple
    output_labels: tuple
    name: str | None
    time_base: TimeBase | None = None

    @property
    def nstates(self):
        """Number of states (int)."""
        return len(self.state_labels)

    @classmethod
    def of(cls, sys):
        """Return the block of a ``control.StateSpace`` (its matrices, labels, name and time base).

        Parameters
        ----------
        sys : control.StateSpace

        Returns
        -------
        NamedBlock

        See Also
        --------
        to_statespace : the way back.

        Examples
        --------
        >>> import control
        >>> from unsteady_ss.lti import NamedBlock
        >>> NamedBlock.of(control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], name="lag")).nstates
        1
        """
        return cls(np.asarray(sys.A), np.asarray(sys.B), np.asarray(sys.C), np.asarray(sys.D),
                   tuple(sys.state_labels), tuple(sys.input_labels), tuple(sys.output_labels),
                   sys.name, time_base_of(sys))

    @classmethod
    def gain(cls, value, input_name, output_name, name):
        """Return the static gain ``output = value * input`` (:func:`gain_block` unchecked).

        Parameters
        ----------
        value : float
        input_name, output_name, name : str

        Returns
        -------
        NamedBlock

        See Also
        --------
        gain_block : the checked ``control.StateSpace``.

        Examples
        --------
        >>> from unsteady_ss.lti import NamedBlock
        >>> NamedBlock.gain(0.5, "alpha", "eps", "downwash").D
        array([[0.5]])
        """
        return cls(_EMPTY, _EMPTY_ROWS[1], _EMPTY_COLUMN, np.array([[value]]), (), (input_name,),
                   (output_name,), name)

    @classmethod
    def static(cls, gains, inputs, output, name):
        """Return the static block ``output = sum gains_i inputs_i`` (no checks).

        Parameters
        ----------
        gains : sequence of float
            One per input.
        inputs : sequence of str
            Distinct signals.
        output, name : str

        Returns
        -------
        NamedBlock

        See Also
        --------
        gain : one input.

        Examples
        --------
        >>> from unsteady_ss.lti import NamedBlock
        >>> NamedBlock.static([0.5, -1.0], ["eps_regular", "ei"], "eps", "downwash").D
        array([[ 0.5, -1. ]])
        """
        b = _EMPTY_ROWS[len(inputs)] if len(inputs) < len(_EMPTY_ROWS) else np.zeros(
            (0, len(inputs)))
        return cls(_EMPTY, b, _EMPTY_COLUMN, np.array([gains], dtype=float), (), tuple(inputs),
                   (output,), name)

    @classmethod
    def summing(cls, inputs, output, name):
        """Return the summing junction of `inputs`, ``"-x"`` subtracted (:func:`summing_block` unchecked).

        Parameters
        ----------
        inputs : sequence of str
            Distinct signals, each ``"x"`` or ``"-x"``.
        output, name : str

        Returns
        -------
        NamedBlock

        See Also
        --------
        summing_block : the checked ``control.StateSpace``.

        Examples
        --------
        >>> from unsteady_ss.lti import NamedBlock
        >>> NamedBlock.summing(["alpha", "-eps"], "alpha_t", "alpha_t").D
        array([[ 1., -1.]])
        """
        return cls.static([-1.0 if label.startswith("-") else 1.0 for label in inputs],
                          [label[1:] if label.startswith("-") else label for label in inputs],
                          output, name)

    def renamed(self, inputs=None, outputs=None):
        """Return the block with some signals renamed.

        Parameters
        ----------
        inputs, outputs : dict, optional
            ``{old: new}`` names of inputs and outputs.

        Returns
        -------
        NamedBlock

        See Also
        --------
        NamedBlock : the record.

        Examples
        --------
        >>> from unsteady_ss.lti import NamedBlock
        >>> NamedBlock.gain(2.0, "alpha", "CL", "lift").renamed({"alpha": "alpha_w"}).input_labels
        ('alpha_w',)
        """
        inputs, outputs = inputs or {}, outputs or {}
        return self._replace(input_labels=tuple(inputs.get(n, n) for n in self.input_labels),
                             output_labels=tuple(outputs.get(n, n) for n in self.output_labels))

    def to_statespace(self, name=None, *, dt=None):
        """Return the block as a continuous ``control.StateSpace`` (its time base recorded).

        Parameters
        ----------
        name : str, optional
            The system name (default the block's).
        dt : 0, optional
            python-control's time step; default 0 for a block with states,
            and for a static one python-control's default (None,
            unspecified, what ``control.ss`` gives a static gain).

        Returns
        -------
        control.StateSpace

        See Also
        --------
        of : the way back.

        Examples
        --------
        >>> from unsteady_ss.lti import NamedBlock
        >>> NamedBlock.summing(["a", "-b"], "y", "sum").to_statespace().input_labels
        ['a', 'b']
        """
        name = self.name if name is None else name
        kwargs = {} if name is None else {"name": name}
        if dt is not None or self.state_labels:
            kwargs["dt"] = 0 if dt is None else dt
        sys = control.StateSpace(self.A, self.B, self.C, self.D,
                                 states=list(self.state_labels), inputs=list(self.input_labels),
                                 outputs=list(self.output_labels), **kwargs)
        return sys if self.time_base is None else mark_time_base(sys, self.time_base)


def signal_name(value, what):
    """Return `value` if it is a nonempty string, or raise naming `what`.

    The one check of a signal, state or system name that the blocks and
    the layers above them share.

    Parameters
    ----------
    value : object
        A signal, state or system name.
    what : str
        The argument's name for the message.

    Returns
    -------
    str
        `value` itself.

    Raises
    ------
    TypeError
        If `value` is not a str, or is empty.

    See Also
    --------
    gain_block, summing_block, connect_blocks : the blocks whose names it checks.

    Examples
    --------
    >>> from unsteady_ss.lti import signal_name
    >>> signal_name("CL_w", "output_name")
    'CL_w'
    >>> signal_name("", "output_name")
    Traceback (most recent call last):
        ...
    TypeError: output_name must be a nonempty string; got an empty str
    """
    return as_instance(value, what, str, "a nonempty string", nonempty=True)


def gain_block(value, input_name, output_name, name):
    """Build the static gain ``output = value * input`` as a named ``control.StateSpace``.

    Parameters
    ----------
    value : float
        The gain (finite), in the output's units per the input's.
    input_name, output_name, name : str
        Signal names and system name.

    Returns
    -------
    control.StateSpace
        No states, one input, one output; ``D = [[value]]``. It records no
        time base, so it connects to blocks in either
        (:func:`connect_blocks`).

    Raises
    ------
    TypeError
        For a `value` that is not a real number, or a name that is not a
        nonempty str.
    ValueError
        For a `value` that is not finite.

    See Also
    --------
    summing_block : the other static block.
    connect_blocks : connects blocks by their signal names.

    Examples
    --------
    >>> from unsteady_ss.lti import gain_block
    >>> gain = gain_block(2.0, "alpha", "CL", name="lift")
    >>> gain.D, gain.input_labels, gain.output_labels
    (array([[2.]]), ['alpha'], ['CL'])
    """
    value = as_finite_scalar(value, "value")
    return NamedBlock.gain(value, signal_name(input_name, "input_name"),
                           signal_name(output_name, "output_name"),
                           signal_name(name, "name")).to_statespace()


def summing_block(inputs, output, name):
    """Build a summing junction (as ``control.summing_junction``); a ``"-x"`` input is subtracted.

    The same block as ``control.summing_junction`` makes, made by
    ``control.ss`` directly: one object where that function made two,
    0.18 against 0.05 ms a call (the model builds now connect
    :meth:`NamedBlock.summing` records, without python-control).

    Parameters
    ----------
    inputs : sequence of str
        The summed signals, each once (``"x"`` and ``"-x"`` are the same
        signal); a string alone is refused (``list("ab")`` would sum ``a``
        and ``b``).
    output, name : str
        Output signal and system name.

    Returns
    -------
    control.StateSpace
        A static gain of ``+1`` or ``-1`` per input.

    Raises
    ------
    TypeError
        For `inputs` that is a string or not iterable, or a name not a str.
    ValueError
        For no inputs, or a signal named twice (python-control would keep
        one label for two inputs).

    See Also
    --------
    gain_block : the other static block.
    connect_blocks : connects blocks by their signal names.

    Examples
    --------
    >>> from unsteady_ss.lti import summing_block
    >>> total = summing_block(["CL_w", "-CL_t"], "CL", name="sum")
    >>> total.D, total.input_labels
    (array([[ 1., -1.]]), ['CL_w', 'CL_t'])
    """
    inputs = list(as_names(inputs, "inputs", distinct=False, nonempty=True))
    # "x" and "-x" are one signal: control.ss would keep one label for two inputs
    as_names([label[1:] if label.startswith("-") else label for label in inputs], "inputs")
    return NamedBlock.summing(inputs, signal_name(output, "output"),
                              signal_name(name, "name")).to_statespace()


def connect_blocks(blocks, inputs, outputs, name):
    """Interconnect named blocks by signal names, keeping the blocks' state names.

    The same interconnection as ``control.interconnect(blocks, inplist=inputs,
    outlist=outputs)`` with implicit (name-matched) connections: every block
    input is fed by the block output of that name and/or by the external
    input of that name (the two summed when both exist, as interconnect
    does); each external output is the block output of that name. With
    ``u`` the stacked block inputs, ``y = C x + D u`` the stacked block
    outputs, ``u = M y + E w`` (``w`` the external inputs) gives
    ``(I - M D) u = M C x + E w``, solved once: this also resolves algebraic
    loops, which control.interconnect refuses ("algebraic loop detected").

    Parameters
    ----------
    blocks : sequence of control.StateSpace
        Continuous blocks with distinct names, each output name given by one
        block only.
    inputs, outputs : list of str
        External signals of the result, without repeats. Every input must
        feed some block input, every output must be a block output.
    name : str
        System name.

    Returns
    -------
    control.StateSpace
        Continuous; its states are the blocks' own labels, in block order.
        It records the time base (:func:`unsteady_ss.time_base_of`) that
        the blocks record (blocks recording none, such as gains, agree with
        any); of blocks in seconds scaled at different chords (a tail's lag
        in tail half-chords), the first one's.

    Raises
    ------
    ValueError
        For a block input fed by nothing, a block output used nowhere, an
        output name given by two blocks, a state name of two blocks, an
        unknown external signal, a repeated name, a singular algebraic loop,
        naming the signals, or
        blocks recorded in different time bases (seconds and half-chords).
    TypeError
        If `blocks` is not a list of ``control.StateSpace`` (a single block
        alone is refused), or a name is not a str.

    See Also
    --------
    gain_block, summing_block : static blocks to connect.
    ExponentialModel.to_statespace : a lag-state block.
    control.interconnect : python-control's general interconnection.

    Notes
    -----
    ``control.interconnect`` builds its result by numerical linearisation
    with fixed-point passes over the blocks, which took 1.0 ms per
    quasi-steady Navion model (4.0 ms unsteady, 19.7 ms with the gust),
    about half of ``output_error``'s time on the Table 1 case; this
    construction takes 0.12, 0.14 and 0.25 ms for the same blocks
    (``benchmarks/bench_estimation.py``, "model builds"), and agrees with
    ``control.interconnect`` to 1e-13 for every model the package builds
    through it (``tests/lti/test_connect_blocks.py``).

    Examples
    --------
    A wing's lag states (Jones's Wagner function) and a tail gain, summed:

    >>> import unsteady_ss as us
    >>> from unsteady_ss.lti import connect_blocks, gain_block, summing_block
    >>> wing = us.JONES_WAGNER.to_statespace(output_name="CL_w", time_base="half_chords",
    ...                                      name="wing")
    >>> blocks = [wing, gain_block(0.5, "alpha", "CL_t", "tail"),
    ...           summing_block(["CL_w", "CL_t"], "CL", "sum")]
    >>> sys = connect_blocks(blocks, ["alpha"], ["CL"], name="lift")
    >>> sys.state_labels, round(float(sys.dcgain()), 6), str(us.time_base_of(sys))
    (['CL_w_lag1', 'CL_w_lag2'], 1.5, 'half_chords')
    """
    blocks = _checked_blocks(blocks)
    _common_time_base(blocks)
    inputs, outputs = list(as_names(inputs, "inputs")), list(as_names(outputs, "outputs"))
    name = signal_name(name, "name")
    _check_signals([label for block in blocks for label in block.input_labels],
                   _owned_labels(blocks, "output"), inputs, outputs)
    _owned_labels(blocks, "state")
    return connect_named([NamedBlock.of(block) for block in blocks], inputs, outputs,
                         name).to_statespace(dt=0)


def connect_named(blocks, inputs, outputs, name):
    """Interconnect named blocks by signal names (:func:`connect_blocks` of checked blocks).

    The kernel of :func:`connect_blocks`, and of the model builders, which
    check what they connect once, where they are called.

    Parameters
    ----------
    blocks : sequence of NamedBlock
        Continuous blocks, each state and output name of one block only,
        in one time base (static blocks: none).
    inputs, outputs : sequence of str
        External signals, distinct; every block input fed, every block
        output used, every external output a block output.
    name : str
        System name.

    Returns
    -------
    NamedBlock
        States the blocks' own, in block order; the time base of the first
        block that has one.

    Raises
    ------
    ValueError
        For a singular algebraic loop.

    See Also
    --------
    connect_blocks : the same, checked, of ``control.StateSpace`` blocks.

    Examples
    --------
    >>> from unsteady_ss.lti import NamedBlock, connect_named
    >>> blocks = [NamedBlock.gain(2.0, "r", "a", "g1"), NamedBlock.gain(-3.0, "a", "y", "g2")]
    >>> connect_named(blocks, ["r"], ["y"], "chain").D
    array([[-6.]])
    """
    inputs, outputs = tuple(inputs), tuple(outputs)
    plan = _plan(tuple((block.state_labels, block.input_labels, block.output_labels)
                       for block in blocks), inputs, outputs)
    a, b, c, d = _stacked_matrices(blocks, plan)
    m, e = plan.from_outputs, plan.from_inputs
    gain = _loop_solve(plan.identity - m @ d, np.hstack([m @ c, e]), plan.in_labels,
                       plan.identity, name)
    feed_x, feed_w = gain[:, :a.shape[0]], gain[:, a.shape[0]:]  # u = feed_x x + feed_w w
    rows = plan.rows
    time_base = next((block.time_base for block in blocks if block.time_base is not None), None)
    return NamedBlock(a + b @ feed_x, b @ feed_w, (c + d @ feed_x)[rows], (d @ feed_w)[rows],
                      plan.states, inputs, outputs, name, time_base)


def connect_named_derivatives(blocks, derivatives, inputs, outputs, name):
    """Interconnect named blocks and differentiate the result (:func:`connect_named`'s chain rule).

    With the stacked block matrices ``a, b, c, d``, the connection ``u = M
    y + E w`` and ``G = (I - M d)^-1 [M c, E] = [F_x, F_w]`` (the block
    inputs ``u = F_x x + F_w w``), the model is ``A = a + b F_x``, ``B = b
    F_w``, ``C = c + d F_x``, ``D = d F_w`` (its output rows). Their
    derivatives with respect to a parameter ``theta_k``, given the blocks'
    own ``da, db, dc, dd``, are ``dG = (I - M d)^-1 (M dd G + [M dc, 0])``
    and ``dA = da + db F_x + b dF_x``, ``dB = db F_w + b dF_w``, ``dC = dc
    + dd F_x + d dF_x``, ``dD = dd F_w + d dF_w``: exact, every parameter at
    once, the algebraic loop's inverse differentiated rather than the
    connection made again per parameter.

    Parameters
    ----------
    blocks : sequence of NamedBlock
        As for :func:`connect_named` (checked by the caller).
    derivatives : sequence of tuple or None
        Per block, ``(dA, dB, dC, dD)`` with the parameters first: shapes
        ``(p,) + block.A.shape`` and so on (zeros where a parameter does
        not enter the block); None for a block no parameter enters.
    inputs, outputs : sequence of str
        External signals, as for :func:`connect_named`.
    name : str
        System name.

    Returns
    -------
    sys : NamedBlock
        :func:`connect_named`'s result.
    derivatives : tuple of numpy.ndarray
        ``(dA, dB, dC, dD)`` of `sys`, shapes ``(p,) + sys.A.shape`` and so on.

    Raises
    ------
    ValueError
        For a singular algebraic loop.

    See Also
    --------
    connect_named : the interconnection alone.

    Examples
    --------
    ``y = k2 k1 r`` through two gains; ``dD/dk1 = k2``:

    >>> import numpy as np
    >>> from unsteady_ss.lti import NamedBlock, connect_named_derivatives
    >>> blocks = [NamedBlock.gain(2.0, "r", "a", "g1"), NamedBlock.gain(-3.0, "a", "y", "g2")]
    >>> e, z = np.ones((1, 1, 1)), np.zeros((1, 1, 1))
    >>> sys, (da, db, dc, dd) = connect_named_derivatives(
    ...     blocks, [(z[:, :0, :0], z[:, :0], z[:, :, :0], e), (z[:, :0, :0], z[:, :0],
    ...                                                       z[:, :, :0], z)],
    ...     ["r"], ["y"], "chain")
    >>> float(sys.D[0, 0]), float(dd[0, 0, 0])
    (-6.0, -3.0)
    """
    inputs, outputs = tuple(inputs), tuple(outputs)
    plan = _plan(tuple((block.state_labels, block.input_labels, block.output_labels)
                       for block in blocks), inputs, outputs)
    a, b, c, d = _stacked_matrices(blocks, plan)
    count = next((part[0].shape[0] for part in derivatives if part is not None), 0)
    # the derivatives held (rows, parameters, columns): a product from either side is one
    # two-dimensional product for every parameter at once
    da, db, dc, dd = _stacked_derivatives(derivatives, plan, count)
    m, e = plan.from_outputs, plan.from_inputs
    loop = plan.identity - m @ d
    gain = _loop_solve(loop, np.hstack([m @ c, e]), plan.in_labels, plan.identity, name)
    n, (ins, k) = a.shape[0], gain.shape
    feed_x, feed_w = gain[:, :n], gain[:, n:]

    def right(x, g):  # x (r, p, q) @ g (q, s), every parameter
        return (x.reshape(-1, x.shape[2]) @ g).reshape(x.shape[0], count, g.shape[1])

    def left(g, x):  # g (s, r) @ x (r, p, q), every parameter
        return (g @ x.reshape(x.shape[0], -1)).reshape(g.shape[0], count, x.shape[2])

    rhs = left(m, right(dd, gain))  # M dd G + [M dc, 0]
    rhs[:, :, :n] += left(m, dc)
    dgain = np.linalg.solve(loop, rhs.reshape(ins, -1)).reshape(ins, count, k)
    dfx, dfw = dgain[:, :, :n], dgain[:, :, n:]
    rows = plan.rows
    time_base = next((block.time_base for block in blocks if block.time_base is not None), None)
    sys = NamedBlock(a + b @ feed_x, b @ feed_w, (c + d @ feed_x)[rows], (d @ feed_w)[rows],
                     plan.states, inputs, outputs, name, time_base)
    parts = (da + right(db, feed_x) + left(b, dfx), right(db, feed_w) + left(b, dfw),
             (dc + right(dd, feed_x) + left(d, dfx))[rows],
             (right(dd, feed_w) + left(d, dfw))[rows])
    return sys, tuple(np.ascontiguousarray(part.transpose(1, 0, 2)) for part in parts)


class _Plan(NamedTuple):
    """What :func:`connect_named` derives from the names alone (kept per structure)."""

    slices: tuple  # per block: (x0, x1, i0, i1, o0, o1) of its states, inputs, outputs
    sizes: tuple  # (n, m, p) stacked
    from_outputs: np.ndarray  # M: block inputs from block outputs (read-only)
    from_inputs: np.ndarray  # E: block inputs from external inputs (read-only)
    identity: np.ndarray  # I of the block inputs (read-only)
    rows: np.ndarray  # the external outputs' rows of the stacked outputs (read-only)
    states: tuple
    in_labels: list


@functools.lru_cache(maxsize=CONNECTION_CACHE_SIZE)
def _plan(structure, inputs, outputs):
    """The :class:`_Plan` of blocks of `structure` ((states, inputs, outputs) names per block).

    Every build of one model connects blocks of the same names: the
    connection maps, the slices and the rows are made once (about 60 us).
    """
    slices, ends = [], (0, 0, 0)
    for states, ins, outs in structure:
        start, ends = ends, (ends[0] + len(states), ends[1] + len(ins), ends[2] + len(outs))
        slices.append((start[0], ends[0], start[1], ends[1], start[2], ends[2]))
    in_labels = [label for _, ins, _ in structure for label in ins]
    out_labels = [label for _, _, outs in structure for label in outs]
    # Connection maps: block inputs from block outputs (M), from external inputs (E)
    maps = (_match(in_labels, out_labels), _match(in_labels, inputs), np.eye(len(in_labels)))
    for matrix in maps:
        matrix.flags.writeable = False
    rows = np.array([out_labels.index(label) for label in outputs], dtype=np.intp)
    rows.flags.writeable = False
    return _Plan(tuple(slices), ends, *maps, rows,
                 tuple(label for states, _, _ in structure for label in states), in_labels)


def _common_time_base(blocks):
    """The time base the blocks record (None if none does); refuse a mixture of kinds.

    A block in half-chord time connected to one in seconds would read its
    rates in the wrong unit (by ``2U/c``), a plausible but wrong model.
    Blocks in seconds agree whatever airspeed and chord scaled them; the
    first block's time base is kept.
    """
    recorded = {}
    for block in blocks:
        base = time_base_of(block)
        if base is not None:
            recorded.setdefault(base.kind, (base, block.name))
    if len(recorded) > 1:
        raise ValueError("blocks must share one time base; got " + ", ".join(
            f"{kind!r} (block {owner!r})" for kind, (_, owner) in recorded.items())
            + f" (attribute {TIME_BASE_ATTRIBUTE!r}): build them all in seconds or all in "
            "half-chord time")
    return next(iter(recorded.values()), (None, None))[0]


def _checked_blocks(blocks):
    """The blocks as a list of continuous ``control.StateSpace`` with distinct names."""
    blocks = as_sequence(blocks, "blocks", "a list of control.StateSpace (put a single block "
                         "in a list)", refused=(control.StateSpace,), nonempty=True)
    for i, block in enumerate(blocks):
        as_statespace(block, f"blocks[{i}]")
        counts = (len(block.state_labels), len(block.input_labels), len(block.output_labels))
        if counts != (block.nstates, block.ninputs, block.noutputs):  # a label given twice
            raise ValueError(f"blocks[{i}] ({block.name!r}) has repeated signal or state names: "
                             f"{counts} labels for {block.nstates} states, {block.ninputs} "
                             f"inputs and {block.noutputs} outputs")
    # a name given to two blocks: control.interconnect warns on this
    as_names([block.name for block in blocks], "blocks (their names)")
    return list(blocks)


def _stacked_matrices(blocks, plan):
    """Block-diagonal A, B, C, D of `blocks`, in block order (slices of their `plan`).

    Written out rather than ``scipy.linalg.block_diag``, which took 70 us a
    call here (its array-API dispatch), a fifth of a quasi-steady build.
    """
    n, m, p = plan.sizes
    a, b, c, d = np.zeros((n, n)), np.zeros((n, m)), np.zeros((p, n)), np.zeros((p, m))
    for block, (xs, xe, is_, ie, os_, oe) in zip(blocks, plan.slices, strict=True):
        if xe > xs:  # a static block has no A, B, C
            a[xs:xe, xs:xe], b[xs:xe, is_:ie] = block.A, block.B
            c[os_:oe, xs:xe] = block.C
        d[os_:oe, is_:ie] = block.D
    return a, b, c, d


def _stacked_derivatives(derivatives, plan, count):
    """:func:`_stacked_matrices` of the blocks' derivatives (None: zero), as (rows, p, columns)."""
    n, m, p = plan.sizes
    da, db = np.zeros((n, count, n)), np.zeros((n, count, m))
    dc, dd = np.zeros((p, count, n)), np.zeros((p, count, m))
    for part, (xs, xe, is_, ie, os_, oe) in zip(derivatives, plan.slices, strict=True):
        if part is None:
            continue
        bda, bdb, bdc, bdd = (np.asarray(x).transpose(1, 0, 2) for x in part)
        if xe > xs:
            da[xs:xe, :, xs:xe], db[xs:xe, :, is_:ie] = bda, bdb
            dc[os_:oe, :, xs:xe] = bdc
        dd[os_:oe, :, is_:ie] = bdd
    return da, db, dc, dd


def _owned_labels(blocks, kind):
    """The stacked ``"state"`` or ``"output"`` labels; a label of two blocks is refused.

    control.ss keeps its labels in a dict: a repeated state label would
    leave the result with fewer labels than states, the later block's
    overwriting the earlier's index; control.interconnect would silently
    sum outputs of one name wherever it is used. No model of the package
    means either.
    """
    hint = " (give one a state_prefix of its own)" if kind == "state" else ""
    owner = {}
    for block in blocks:
        for label in getattr(block, f"{kind}_labels"):
            if label in owner:
                raise ValueError(f"blocks: the {kind} {label!r} is in both {owner[label]!r} "
                                 f"and {block.name!r}{hint}")
            owner[label] = block.name
    return list(owner)


def _unmatched_signals(in_labels, out_labels, inputs, outputs):
    """``"<kind> '<label>' <fault>"`` of every external signal or block signal that matches none."""
    fed, made = set(in_labels), set(out_labels)
    return [f"{kind} {label!r} {fault}" for labels, known, kind, fault in (
        (inputs, fed, "external input", "feeds no block input"),
        (outputs, made, "external output", "is no block output"),
        (dict.fromkeys(in_labels), made | set(inputs), "block input",
         "is fed by no block output or external input"),
        (out_labels, fed | set(outputs), "block output",
         "is used by no block input or external output"))
        for label in labels if label not in known]


def _check_signals(in_labels, out_labels, inputs, outputs):
    """Refuse unknown external signals and unconnected block inputs or outputs."""
    problems = _unmatched_signals(in_labels, out_labels, inputs, outputs)
    if problems:
        raise ValueError("connect_blocks: " + "; ".join(problems))


def _match(rows, cols):
    """0/1 matrix with 1 where the row name equals the column name."""
    return (np.asarray(rows, dtype=object)[:, None]
            == np.asarray(cols, dtype=object)[None, :]).astype(float).reshape(len(rows),
                                                                             len(cols))


def _loop_solve(loop, rhs, in_labels, identity, name):
    """Solve ``(I - L) gain = rhs``, ``L = M D``; refuse a singular loop of system `name`.

    Feed-through chains without a loop (the graph of ``L`` acyclic) are
    resolved by passes ``gain = rhs + L gain`` until nothing changes, as
    control.interconnect does: each entry is then a product along the chain,
    the same bits whatever other blocks are connected (a gust added to a
    model leaves its other entries unchanged). An entry is final after as
    many passes as the longest chain from it, so that many passes are made
    (the passes until nothing changes, without comparing). A true loop is
    solved by LU.
    """
    feed = identity - loop
    pattern = feed != 0.0
    passes = _longest_chain(pattern.shape[0], pattern.tobytes())
    if passes is not None:
        gain = rhs
        for _ in range(passes):
            gain = rhs + feed @ gain
        return gain
    if np.linalg.cond(loop) > 1.0 / np.finfo(float).eps:
        involved = [in_labels[i] for i in np.flatnonzero(np.any(feed != 0.0, 1))]
        raise ValueError(f"{name}: the algebraic loop through {involved} is singular (I - M D "
                         "has no inverse)")
    return np.linalg.solve(loop, rhs)


@functools.lru_cache(maxsize=CONNECTION_CACHE_SIZE)
def _longest_chain(n, pattern):
    """The edges of the longest path of the graph of the boolean ``(n, n)`` matrix (its bytes).

    None if the graph has a cycle. Kept: a model's builds share the pattern.
    """
    pattern = np.frombuffer(pattern, dtype=bool).reshape(n, n).astype(np.int64)
    reach = pattern  # paths of k + 1 edges
    for k in range(n + 1):
        if not reach.any():
            return k
        reach = np.minimum(reach @ pattern, 1)
    return None
