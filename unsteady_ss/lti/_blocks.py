"""Named-signal building blocks: gains, summing junctions, interconnection.

Every model of the package is a ``control.StateSpace`` whose states, inputs
and outputs are named; larger models are built from named blocks by
:func:`connect_blocks`, which keeps the blocks' own state names. Signal names
follow one convention everywhere (see the README, "Signal names"):
``CL_w``, ``CL_t`` for the wing and tail lift, ``eps`` for the downwash,
``alpha_t`` for the tail's angle of attack, lag states ``<output>_lag<i>``.
"""

from __future__ import annotations

import control
import numpy as np

from .._timebase import TIME_BASE_ATTRIBUTE, mark_time_base, time_base_of
from .._validation import as_finite_scalar, as_names, as_statespace

__all__ = ["connect_blocks", "gain_block", "signal_name", "summing_block"]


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
    TypeError: output_name must be a nonempty string; got ''
    """
    if not isinstance(value, str) or not value:
        raise TypeError(f"{what} must be a nonempty string; got {value!r}")
    return value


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
    return control.ss([], [], [], [[value]], inputs=[signal_name(input_name, "input_name")],
                      outputs=[signal_name(output_name, "output_name")],
                      name=signal_name(name, "name"))


def summing_block(inputs, output, name):
    """Build a summing junction (as ``control.summing_junction``); a ``"-x"`` input is subtracted.

    The same block as ``control.summing_junction`` makes, made by
    ``control.ss`` directly: one object where that function made two,
    0.18 against 0.05 ms a call, which every aircraft model build paid.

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
    labels = as_names([label[1:] if label.startswith("-") else label for label in inputs],
                      "inputs")
    signs = [[-1.0 if label.startswith("-") else 1.0 for label in inputs]]
    return control.ss(np.zeros((0, 0)), np.zeros((0, len(inputs))), np.zeros((1, 0)), signs,
                      inputs=list(labels), outputs=[signal_name(output, "output")],
                      name=signal_name(name, "name"))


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
    time_base = _common_time_base(blocks)
    inputs, outputs = list(as_names(inputs, "inputs")), list(as_names(outputs, "outputs"))
    name = signal_name(name, "name")
    a, b, c, d = _stacked_matrices(blocks)
    in_labels = [label for block in blocks for label in block.input_labels]
    out_labels = _owned_labels(blocks, "output")
    _check_signals(in_labels, out_labels, inputs, outputs)
    # Connection maps: block inputs from block outputs (M), from external inputs (E)
    m = _match(in_labels, out_labels)
    e = _match(in_labels, inputs)
    gain = _loop_solve(np.eye(len(in_labels)) - m @ d, np.hstack([m @ c, e]), in_labels)
    feed_x, feed_w = gain[:, :a.shape[0]], gain[:, a.shape[0]:]  # u = feed_x x + feed_w w
    rows = [out_labels.index(label) for label in outputs]
    states = _owned_labels(blocks, "state")
    sys = control.ss(a + b @ feed_x, b @ feed_w, (c + d @ feed_x)[rows], (d @ feed_w)[rows],
                     states=states, inputs=inputs, outputs=outputs, name=name, dt=0)
    return sys if time_base is None else mark_time_base(sys, time_base)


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
    if isinstance(blocks, control.StateSpace) or not hasattr(blocks, "__iter__"):
        raise TypeError(f"blocks must be a list of control.StateSpace; got "
                        f"{type(blocks).__name__} (put a single block in a list)")
    blocks = list(blocks)
    if not blocks:
        raise ValueError("blocks must hold at least one control.StateSpace; got none")
    names = set()
    for i, block in enumerate(blocks):
        as_statespace(block, f"blocks[{i}]")
        counts = (len(block.state_labels), len(block.input_labels), len(block.output_labels))
        if counts != (block.nstates, block.ninputs, block.noutputs):  # a label given twice
            raise ValueError(f"blocks[{i}] ({block.name!r}) has repeated signal or state names: "
                             f"{counts} labels for {block.nstates} states, {block.ninputs} "
                             f"inputs and {block.noutputs} outputs")
        if block.name in names:  # control.interconnect warns on this
            raise ValueError(f"blocks: the name {block.name!r} is given to two blocks")
        names.add(block.name)
    return blocks


def _stacked_matrices(blocks):
    """Block-diagonal A, B, C, D of `blocks`, in block order.

    Written out rather than ``scipy.linalg.block_diag``, which took 70 us a
    call here (its array-API dispatch), a fifth of a quasi-steady build.
    """
    sizes = np.array([(block.nstates, block.ninputs, block.noutputs) for block in blocks])
    ends = np.cumsum(sizes, axis=0)
    n, m, p = ends[-1]
    a, b, c, d = np.zeros((n, n)), np.zeros((n, m)), np.zeros((p, n)), np.zeros((p, m))
    for block, (ns, ni, no), (xe, ie, oe) in zip(blocks, sizes, ends, strict=True):
        xs, is_, os_ = xe - ns, ie - ni, oe - no
        a[xs:xe, xs:xe], b[xs:xe, is_:ie] = block.A, block.B
        c[os_:oe, xs:xe], d[os_:oe, is_:ie] = block.C, block.D
    return a, b, c, d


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


def _check_signals(in_labels, out_labels, inputs, outputs):
    """Refuse unknown external signals and unconnected block inputs or outputs."""
    fed, made = set(in_labels), set(out_labels)
    problems = [f"{kind} {label!r} {fault}" for labels, known, kind, fault in (
        (inputs, fed, "external input", "feeds no block input"),
        (outputs, made, "external output", "is no block output"),
        (dict.fromkeys(in_labels), made | set(inputs), "block input",
         "is fed by no block output or external input"),
        (out_labels, fed | set(outputs), "block output",
         "is used by no block input or external output"))
        for label in labels if label not in known]
    if problems:
        raise ValueError("connect_blocks: " + "; ".join(problems))


def _match(rows, cols):
    """0/1 matrix with 1 where the row name equals the column name."""
    return (np.asarray(rows, dtype=object)[:, None]
            == np.asarray(cols, dtype=object)[None, :]).astype(float).reshape(len(rows),
                                                                             len(cols))


def _loop_solve(loop, rhs, in_labels):
    """Solve ``(I - L) gain = rhs``, ``L = M D``; refuse a singular algebraic loop.

    Feed-through chains without a loop (the graph of ``L`` acyclic) are
    resolved by passes ``gain = rhs + L gain`` until nothing changes, as
    control.interconnect does: each entry is then a product along the chain,
    the same bits whatever other blocks are connected (a gust added to a
    model leaves its other entries unchanged). A true loop is solved by LU.
    """
    feed = np.eye(loop.shape[0]) - loop
    if _acyclic(feed != 0.0):
        gain = rhs
        for _ in range(loop.shape[0] + 1):  # at most the chain length
            step = rhs + feed @ gain
            if np.array_equal(step, gain):
                break
            gain = step
        return gain
    if np.linalg.cond(loop) > 1.0 / np.finfo(float).eps:
        involved = [in_labels[i] for i in np.flatnonzero(np.any(feed != 0.0, 1))]
        raise ValueError(f"connect_blocks: the algebraic loop through {involved} is singular "
                         "(I - M D has no inverse)")
    return np.linalg.solve(loop, rhs)


def _acyclic(pattern):
    """Whether the directed graph of the boolean matrix `pattern` has no cycle."""
    pattern = pattern.astype(np.int64)
    reach = pattern
    for _ in range(pattern.shape[0]):
        if not reach.any():
            return True
        reach = np.minimum(reach @ pattern, 1)
    return not reach.any()
