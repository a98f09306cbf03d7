"""The first-order-hold simulator of continuous LTI models, with sensitivities.

Inputs are sampled and taken as linear between samples (first-order hold);
the discretisation is exact for such inputs (the matrix exponential of an
augmented matrix, :func:`foh_matrices`). Short records run the recursion
``x_{k+1} = Phi x_k + drive_k`` by recursive doubling over the whole record
(``prefix_recursion``, a few dense matrix products); long ones in a
block-diagonal basis of ``A``, one compiled first-order filter
(``scipy.signal.lfilter``) per mode and a small triangular recursion per
cluster of close eigenvalues. Both handle defective (Jordan) eigenvalues
such as an aircraft model's double integrator.

:func:`simulate_with_sensitivities` integrates a model together with its
*sensitivity equations* ``x_theta' = A x_theta + A_theta x + B_theta u``,
``y_theta = C x_theta + C_theta x + D_theta u`` for given matrix derivatives,
exactly as one augmented first-order-hold system.
"""

from __future__ import annotations

import numpy as np
from scipy import linalg, signal
from scipy.linalg import lapack

from .._threads import single_blas_thread
from .._validation import as_float_array, as_instance, as_int, as_positive_scalar

__all__ = ["block_diagonal_basis", "foh_matrices", "prefix_recursion", "simulate",
           "simulate_with_sensitivities", "simulate_with_sensitivities_trusted",
           "system_matrices", "uses_prefix"]


def system_matrices(a, b, c, d):
    """Validated state-space matrices ``(A, B, C, D)`` as float arrays.

    Parameters
    ----------
    a, b, c, d : array_like
        ``A (n, n)``, ``B (n, m)``, ``C (p, n)``, ``D (p, m)``, finite and
        real; ``n = 0`` (a static gain) is allowed.

    Returns
    -------
    tuple of ndarray

    Raises
    ------
    ValueError, TypeError
        Naming the matrix whose shape or values are wrong.
    """
    a = as_float_array(a, "a", allow_empty=True, ndim=2)
    b = as_float_array(b, "b", allow_empty=True, ndim=2)
    c = as_float_array(c, "c", allow_empty=True, ndim=2)
    d = as_float_array(d, "d", ndim=2)
    if a.size == 0:  # a static gain; python-control stores A as (0, 0) or (1, 0)
        a = np.zeros((0, 0))
    if a.shape[0] != a.shape[1]:
        raise ValueError(f"a must be square; got shape {a.shape}")
    n = a.shape[0]
    m = b.shape[1] if b.size else d.shape[1]
    p = c.shape[0] if c.size else d.shape[0]
    for name, arr, shape in (("b", b, (n, m)), ("c", c, (p, n)), ("d", d, (p, m))):
        if arr.shape != shape and not (arr.size == 0 and 0 in shape):
            raise ValueError(f"{name} must have shape {shape} (n = {n} states from a, m = {m} "
                             f"inputs from b, p = {p} outputs from c); got {arr.shape}")
    return a, b.reshape(n, m), c.reshape(p, n), d


def _inputs_and_start(u, x0, n, m):
    """Validated input samples ``(N, m)`` and initial state ``(n,)`` (or None)."""
    u = as_float_array(u, "u")
    if u.ndim == 1 and m == 1:
        u = u[:, None]
    if u.ndim != 2 or u.shape[1] != m:
        raise ValueError(f"u must have shape (N, {m}) (one column per input); got {u.shape}")
    if x0 is not None:
        x0 = as_float_array(x0, "x0", allow_empty=True).ravel()
        if x0.size != n:
            raise ValueError(f"x0 must have one value per state ({n}); got {x0.size}")
    return u, x0


def foh_matrices(a, b, dt):
    """Return the exact discretisation for inputs linear between samples (first-order hold).

    ``exp([[A, B, 0], [0, 0, I/dt], [0, 0, 0]] dt) = [[Phi, G1, G2], ...]``;
    ``x_{k+1} = Phi x_k + (G1 - G2) u_k + G2 u_{k+1}``.

    Parameters
    ----------
    a : array_like, shape (n, n) or (k, n, n)
        State matrix, finite, in the time unit of `dt` (per second for the
        aircraft models); or a stack of `k` of them, sampled in one call.
    b : array_like, shape (n, m) or (k, n, m)
        Input matrix, finite: one for all the stack's models, or one each.
    dt : float
        Sample interval, > 0 (seconds for the aircraft models).

    Returns
    -------
    Phi : ndarray, shape (n, n) or (k, n, n)
        ``exp(A dt)``.
    G1 : ndarray, shape (n, m) or (k, n, m)
        ``int_0^dt exp(A (dt - tau)) B dtau``.
    G2 : ndarray, shape (n, m) or (k, n, m)
        ``int_0^dt exp(A (dt - tau)) B tau / dt dtau``.

    Raises
    ------
    TypeError
        For matrices that are not real numbers, or a `dt` that is not a
        real number.
    ValueError
        For matrices that are not finite or not of shapes ``(n, n)`` and
        ``(n, m)``, or a `dt` that is not finite or not > 0.
    FloatingPointError
        If ``exp(A dt)`` overflows.

    See Also
    --------
    simulate : runs the recursion these matrices define.
    scipy.signal.cont2discrete : the same hold (``method="foh"``) in another
        state coordinate.

    Examples
    --------
    A first-order lag ``x' = -x + u``, against the closed forms ``e^-dt``,
    ``1 - e^-dt`` and ``(dt - 1 + e^-dt) / dt``:

    >>> from unsteady_ss.lti import foh_matrices
    >>> [m.round(6) for m in foh_matrices([[-1.0]], [[1.0]], dt=0.1)]
    [array([[0.904837]]), array([[0.095163]]), array([[0.048374]])]

    Two lags at once, each matrix as if sampled alone:

    >>> phi, g1, g2 = foh_matrices([[[-1.0]], [[-2.0]]], [[1.0]], dt=0.1)
    >>> phi.ravel().round(6), g1.ravel().round(6)
    (array([0.904837, 0.818731]), array([0.095163, 0.090635]))
    """
    a = as_float_array(a, "a")
    b = as_float_array(b, "b", allow_empty=True)
    if a.ndim not in (2, 3) or a.shape[-1] != a.shape[-2] or b.ndim not in (2, a.ndim) \
            or b.shape[-2] != a.shape[-1] or (b.ndim == 3 and b.shape[0] != a.shape[0]):
        raise ValueError(f"a must be square (n, n) or a stack (k, n, n), and b (n, m) or "
                         f"(k, n, m) with the same n (and k); got {a.shape} and {b.shape}")
    return _foh_matrices(a, b, as_positive_scalar(dt, "dt"))


def _foh_matrices(a, b, dt):
    """:func:`foh_matrices` of validated arguments (a stack on the first axis too)."""
    n, m = b.shape[-2:]
    big = np.zeros(a.shape[:-2] + (n + 2 * m, n + 2 * m), dtype=np.result_type(a, b, float))
    big[..., :n, :n] = a * dt
    big[..., :n, n:n + m] = b * dt
    big[..., n:n + m, n + m:] = np.eye(m)
    e = _expm(big)  # scipy's expm of a stack: slice by slice, each as alone
    return e[..., :n, :n], e[..., :n, n:n + m], e[..., :n, n + m:]


def _expm(big):
    """``expm`` (batched too), a FloatingPointError instead of overflowing numbers and warnings."""
    with np.errstate(over="ignore", invalid="ignore"):
        e = linalg.expm(big)
    if not np.all(np.isfinite(e)):
        raise FloatingPointError("the transition matrix exp(A dt) overflows: the model grows by "
                                 "more than 1e308 within one sample")
    return e


#: Eigenvalues of ``A`` closer than this, relative to ``1 + max |lambda|``,
#: are simulated together as one cluster (a defective pair such as the
#: double integrator is never split): splitting them would need a basis
#: change of norm ~ 1 / separation.
CLUSTER_TOLERANCE = 1e-3
#: Largest condition number accepted for the block-diagonalising basis;
#: above it the whole model is one cluster (the triangular Schur recursion).
MAX_BASIS_CONDITION = 1e6
#: Records with ``n N log2(N)`` up to this (n states, N samples) run by the
#: dense prefix recursion (``prefix_recursion``, work ``n^2 N log2 N``),
#: longer ones in the block-diagonal basis (work ``~n N`` plus the basis):
#: measured on one core, random stable models, the prefix recursion is 2.7
#: to 5 times faster at N = 1201 for n = 4 to 50 states, and the two break
#: even near N = 3e4 / 6e3 / 3e3 / 3e3 for n = 4 / 14 / 30 / 50.
PREFIX_MAX_WORK = 1.5e6
#: The prefix recursion's rounding grows with the transient growth of the
#: powers it multiplies by, ``||Phi^(2^j)|| / rho(Phi)^(2^j)`` (max row sum
#: over the spectral radius's power: 1 to sqrt(n) for a normal ``Phi``,
#: polynomial in 2^j for a defective one, the hump of a non-normal one): a
#: model above this within the record runs in the block-diagonal basis. A
#: 30-state non-normal model with a transient of 2e5 lost 300 times in
#: accuracy on the prefix path (9e-9 against 3e-11);
#: the Navion's models, whose double integrator makes it grow to 4e2-7e2
#: over 30 s, run at 1e-14.
PREFIX_MAX_TRANSIENT = 1e4
#: A cluster's ``Phi`` whose strictly lower part is below this, relative to
#: its largest entry (rounding of the block-diagonal basis), is taken as
#: triangular and run in real arithmetic.
TRIANGULAR_RTOL = 1e-13
#: Samples per pass: the record is simulated chunk by chunk, every mode's
#: filter and the output product on one chunk while it is in cache (and a
#: mode's state is flushed of subnormals between chunks).
SIM_CHUNK = 4096
#: A mode's carried state below this is set to zero between chunks (about
#: 2**52 times the smallest normal number): no subnormal arithmetic.
FLUSH_BELOW = np.finfo(float).tiny * 2.0**52


def _block_eigenvalues(block):
    """Eigenvalues of a 1x1 or 2x2 real block, in closed form (no LAPACK call)."""
    if block.shape[0] == 1:
        return np.array([complex(block[0, 0])])
    half_trace = 0.5 * (block[0, 0] + block[1, 1])
    root = np.sqrt(complex((0.5 * (block[0, 0] - block[1, 1])) ** 2 + block[0, 1] * block[1, 0]))
    return np.array([half_trace + root, half_trace - root])


def _schur_blocks(tri):
    """``(lo, hi)`` of the 1x1 and 2x2 diagonal blocks of a real Schur form."""
    n = tri.shape[0]
    blocks, i = [], 0
    while i < n:
        size = 2 if i + 1 < n and tri[i + 1, i] != 0.0 else 1
        blocks.append((i, i + size))
        i += size
    return blocks


def _cluster_labels(lam, block):
    """Cluster label per eigenvalue: single linkage within :data:`CLUSTER_TOLERANCE`.

    ``block`` gives each eigenvalue's Schur block: a 2x2 block's pair is
    always one cluster.
    """
    scale = CLUSTER_TOLERANCE * (1.0 + np.max(np.abs(lam)))
    near = (np.abs(lam[:, None] - lam[None, :]) <= scale) | (block[:, None] == block[None, :])
    label = np.arange(lam.size)
    while True:  # each label the smallest index it is connected to
        new = np.min(np.where(near, label[None, :], lam.size), axis=1)
        if np.array_equal(new, label):
            return label
        label = new


def block_diagonal_basis(a):
    """Real ``V`` with ``V^{-1} A V`` block diagonal, and the blocks' index ranges.

    The real Schur form (``A = Q T Q^T``) reordered (LAPACK ``dtrsen``) so
    that each cluster of close eigenvalues (:data:`CLUSTER_TOLERANCE`) is
    contiguous, then decoupled block by block with Sylvester equations
    ``T11 X - X T22 = -T12`` (LAPACK ``dtrsyl``; Bavely & Stewart, Math.
    Comp. 33, 1979). Returns ``(V, V^{-1}, [(lo, hi), ...])``; a single
    range (the whole model) when the basis would be worse conditioned than
    :data:`MAX_BASIS_CONDITION`.

    Parameters
    ----------
    a : ndarray, shape (n, n)
        A real square float matrix, n >= 1 (validated by the caller, as
        :func:`simulate` does; not checked again).

    Returns
    -------
    tuple
    """
    n = a.shape[0]
    tri, v = linalg.schur(a, output="real")
    blocks = _schur_blocks(tri)
    lam = np.concatenate([_block_eigenvalues(tri[lo:hi, lo:hi]) for lo, hi in blocks])
    label = _cluster_labels(lam, np.repeat(np.arange(len(blocks)), [hi - lo for lo, hi in blocks]))
    ranges, lo = [], 0
    while lo < n:  # place the cluster of the trailing part's first block on top, decouple it
        select = (label[lo:] == label[lo]).astype(np.int32)
        if not select.all():
            sub, z, wr, wi, *_, info = lapack.dtrsen(select, tri[lo:, lo:], np.eye(n - lo),
                                                     job="N")
            if info != 0:  # the reordering failed: no split
                return np.eye(n), np.eye(n), [(0, n)]
            tri[lo:, lo:] = sub
            v[:, lo:] = v[:, lo:] @ z
            # the reordered eigenvalues take the labels of the nearest originals
            moved = wr + 1j * wi
            label[lo:] = label[np.argmin(np.abs(moved[:, None] - lam[None, :]), axis=1)]
        hi = lo + int(select.sum())
        if hi < n:
            x, scale, info = lapack.dtrsyl(tri[lo:hi, lo:hi], tri[hi:, hi:], -tri[lo:hi, hi:],
                                           isgn=-1)
            if info < 0:
                return np.eye(n), np.eye(n), [(0, n)]
            tri[lo:hi, hi:] = 0.0  # [[I, -X], [0, I]] T [[I, X], [0, I]] = diag(T11, T22)
            v[:, hi:] += v[:, lo:hi] @ (x / scale)
        ranges.append((lo, hi))
        lo = hi
    if np.linalg.cond(v) > MAX_BASIS_CONDITION:
        return np.eye(n), np.eye(n), [(0, n)]
    return v, np.linalg.inv(v), ranges


@single_blas_thread
def simulate(a, b, c, d, u, dt, x0=None):
    """Return the outputs of a continuous LTI system for sampled inputs (linear in between).

    The exact first-order-hold recursion ``x_{k+1} = Phi x_k + drive_k``
    (:func:`foh_matrices`) is run in a block-diagonal basis of ``A``
    (``block_diagonal_basis``): each real eigenvalue and each complex
    pair is an independent scalar recursion (one compiled
    ``scipy.signal.lfilter`` call per chunk, the input's hold folded
    into its two-tap numerator), and a cluster of close or defective
    eigenvalues (the aircraft models' double integrator) a small triangular
    recursion (real when its block is triangular, else in its complex Schur
    basis). The record is run in chunks of :data:`SIM_CHUNK` samples, each
    mode's filter state carried over, the outputs of a chunk one matrix
    product while it is in cache: O(n N) recursion work plus O(n p N) in
    BLAS, instead of N Python-level steps or O(n^2 N) dense work. Short
    records (``uses_prefix``) run the dense recursion by recursive
    doubling instead (``prefix_recursion``), which needs no basis,
    unless the powers of ``Phi`` grow beyond :data:`PREFIX_MAX_TRANSIENT`.

    Parameters
    ----------
    a, b, c, d : array_like
        State-space matrices ``A (n, n)``, ``B (n, m)``, ``C (p, n)``,
        ``D (p, m)``, in the time unit of `dt` (seconds for the aircraft
        models).
    u : array_like, shape (N, m)
        Inputs at the samples (a 1-D array for a single input).
    dt : float
        Sample interval, > 0.
    x0 : array_like, shape (n,), optional
        Initial state (default 0).

    Returns
    -------
    ndarray, shape (N, p)
        The outputs at the samples.

    Raises
    ------
    ValueError, TypeError
        For matrices of inconsistent shapes, non-finite values, a `dt` that
        is not a positive real number, or `u` / `x0` of the wrong shape.
    FloatingPointError
        If the response overflows (an unstable model over a long record).

    See Also
    --------
    simulate_with_sensitivities : the outputs and their parameter sensitivities.
    foh_matrices : the discretisation.
    control.forced_response : python-control's simulation of a model.

    Examples
    --------
    The step response of ``x' = -x + u``, ``y = x``, against ``1 - e^-t``:

    >>> import numpy as np, unsteady_ss as us
    >>> y = us.simulate([[-1.0]], [[1.0]], [[1.0]], [[0.0]], np.ones(11), dt=0.1)
    >>> y[[0, 10], 0].round(6), round(1 - float(np.exp(-1.0)), 6)
    (array([0.      , 0.632121]), 0.632121)
    """
    a, b, c, d = system_matrices(a, b, c, d)
    dt = as_positive_scalar(dt, "dt")
    u, x0 = _inputs_and_start(u, x0, a.shape[0], b.shape[1])
    return _simulate(a, b, c, d, u, dt, x0)


def _simulate(a, b, c, d, u, dt, x0):
    """:func:`simulate` of validated arguments: float arrays of consistent shapes, ``u (N, m)``."""
    n, n_samples = a.shape[0], u.shape[0]
    if n == 0:
        return u @ d.T
    phi, g1, g2 = _foh_matrices(a, b, dt)
    powers = _prefix_plan(phi, n_samples)
    if powers is not None:  # a short record: the basis costs more than it saves
        with np.errstate(over="ignore", invalid="ignore"):
            x = _prefix_states(phi, np.hstack([g1 - g2, g2]), _input_pairs(u), x0, powers,
                               n_samples)
            return _checked(x.T @ c.T + u @ d.T)
    v, v_inv, ranges = block_diagonal_basis(a)
    # the discretisation in the block basis (block diagonal, as A there)
    a_blk, phi_blk, c_blk = v_inv @ a @ v, v_inv @ phi @ v, c @ v
    gd_blk, g2_blk = v_inv @ (g1 - g2), v_inv @ g2
    x0_blk = np.zeros(n) if x0 is None else v_inv @ x0
    modes, out = [], np.empty((c.shape[0], n + b.shape[1]))  # outputs = out @ rows
    out[:, n:] = d  # y = C x + D u, the inputs being the last rows
    for lo, hi in ranges:
        blk = slice(lo, hi)
        if hi - lo == 1:
            modes.append(_Mode(phi_blk[lo, lo], gd_blk[lo], g2_blk[lo], x0_blk[lo], u[0]))
            out[:, lo] = c_blk[:, lo]
        elif hi - lo == 2 and _is_complex_pair(a_blk[blk, blk]):
            # x_blk = 2 Re(p zeta), zeta = w^T x_blk (p, w: eigenvector pair of the block)
            vec = linalg.eig(a_blk[blk, blk])[1]
            p_vec, w = vec[:, 0], linalg.inv(vec)[0]
            modes.append(_Mode(w @ phi_blk[blk, blk] @ p_vec, w @ gd_blk[blk], w @ g2_blk[blk],
                               w @ x0_blk[blk], u[0]))
            gain = 2.0 * c_blk[:, blk] @ p_vec
            out[:, lo], out[:, lo + 1] = gain.real, -gain.imag
        else:
            modes.append(_Cluster(phi_blk[blk, blk], gd_blk[blk], g2_blk[blk], x0_blk[blk], u[0]))
            out[:, blk] = c_blk[:, blk]
    y = np.empty((n_samples, c.shape[0]))
    rows = np.empty((n + b.shape[1], min(SIM_CHUNK, n_samples)))
    with np.errstate(over="ignore", invalid="ignore"):
        for start in range(0, n_samples, SIM_CHUNK):
            chunk = u[start:start + SIM_CHUNK]
            r = rows[:, :chunk.shape[0]]
            for (lo, hi), mode in zip(ranges, modes, strict=True):
                z = mode.run(chunk)
                if z.ndim == 2:
                    r[lo:hi] = z
                elif hi - lo == 2:
                    r[lo], r[lo + 1] = z.real, z.imag
                else:
                    r[lo] = z.real
            r[n:] = chunk.T
            y[start:start + chunk.shape[0]] = r.T @ out.T
    return _checked(y)


def _checked(y):
    """`y`, or a FloatingPointError if it overflowed."""
    if not np.all(np.isfinite(y)):
        raise FloatingPointError("the response overflowed: the model is unstable over this "
                                 "record (or its inputs are not finite)")
    return y


def uses_prefix(n, n_samples):
    """Whether a record of `n_samples` of an `n`-state model runs by the prefix recursion.

    True when ``n N log2(N)`` is at most :data:`PREFIX_MAX_WORK`.
    """
    return n * n_samples * np.log2(max(n_samples, 2)) <= PREFIX_MAX_WORK


def _prefix_powers(phi, n_samples):
    """``[Phi, Phi^2, Phi^4, ...]``: the powers the prefix recursion uses for `n_samples`.

    ``Phi^(2^j)`` with ``2^j < n_samples``; overflowing powers are infinite
    (no warning).
    """
    powers, shift, power = [], 1, phi
    with np.errstate(over="ignore", invalid="ignore"):
        while shift < n_samples:
            powers.append(power)
            shift *= 2
            if shift < n_samples:  # no power beyond the record's (it could overflow unused)
                power = power @ power
    return powers


def _prefix_plan(phi, n_samples):
    """The powers for the prefix path, or None where the block-diagonal basis must run.

    The prefix path needs a short record (``uses_prefix``) and powers
    whose transient growth stays below :data:`PREFIX_MAX_TRANSIENT` (an
    overflowing power sends the model to the basis too).
    """
    if not uses_prefix(phi.shape[0], n_samples):
        return None
    powers = _prefix_powers(phi, n_samples)
    if not powers:
        return powers
    norms = np.abs(np.stack(powers)).sum(axis=2).max(axis=1)  # max row sum of each power
    if not np.all(np.isfinite(norms)):
        return None  # a power overflowed
    rho = float(np.max(np.abs(np.linalg.eigvals(phi))))
    with np.errstate(divide="ignore"):  # a zero norm is no growth
        growth = np.log(norms) - 2.0 ** np.arange(norms.size) * np.log(max(rho, 1e-300))
    return powers if np.max(growth) <= np.log(PREFIX_MAX_TRANSIENT) else None


def _input_pairs(u):
    """``[u_k; u_{k+1}]`` as rows ``(2m, N)``, ``u_N = 0``: what the first-order hold weighs.

    ``drive_k = (G1 - G2) u_k + G2 u_{k+1} = [G1 - G2, G2] @ pairs[:, k]``.
    """
    m, n_samples = u.shape[1], u.shape[0]
    pairs = np.zeros((2 * m, n_samples))
    pairs[:m] = u.T
    pairs[m:, :-1] = u[1:].T
    return pairs


def _prefix_states(phi, holds, pairs, x0, powers, chunk):
    """States ``(n, N)`` of ``x_{k+1} = Phi x_k + holds @ pairs[:, k]`` by the prefix recursion."""
    n = phi.shape[0]
    start = np.zeros((n, 1)) if x0 is None else np.asarray(x0, dtype=float)[:, None]
    return _chunked_prefix(phi, (holds @ pairs)[:, :, None], start, powers, chunk)[:, :, 0]


def _is_complex_pair(block):
    """Whether a 2x2 real block has a (nondefective) complex-conjugate eigenvalue pair."""
    lam = _block_eigenvalues(block)
    return abs(lam[0].imag) > CLUSTER_TOLERANCE * (1.0 + abs(lam[0]))


class _Mode:
    """``z_k = phi z_{k-1} + gd u_{k-1} + g2 u_k``, ``z_0 = start``, chunk after chunk.

    One coordinate of the first-order hold (:func:`foh_matrices`, ``gd = G1
    - G2``) as a compiled ``lfilter``, its state carried between chunks: for
    a single input the hold is the filter's two-tap numerator ``[g2, gd]``;
    for several, the drive ``g2 u_k + gd u_{k-1}`` is formed per chunk. A
    decaying mode with no input sinks into subnormal numbers, where it can
    stay for good (a factor that rounds to 1) at some 30 times the cost of
    each operation; a carried state below :data:`FLUSH_BELOW` is therefore
    set to zero between chunks (a change of at most that much, in absolute
    terms, to the response).
    """

    def __init__(self, phi, gd, g2, start, u0):
        self.phi, self.gd, self.g2 = phi, np.asarray(gd), np.asarray(g2)
        self.state = np.array([start - self.g2 @ u0])  # so that z_0 = start
        self.previous = 0.0  # gd u_{k-1} at a chunk's start (several inputs)

    def run(self, u):
        """The chunk's values ``(L,)`` for inputs ``u (L, m)``."""
        if u.shape[1] == 1:  # z_k = phi z_{k-1} + gd u_{k-1} + g2 u_k
            z, self.state = signal.lfilter([self.g2[0], self.gd[0]], [1.0, -self.phi], u[:, 0],
                                           zi=self.state)
        else:
            w = u @ self.gd
            drive = u @ self.g2
            drive[1:] += w[:-1]
            drive[0] += self.previous
            self.previous = w[-1]
            z, self.state = signal.lfilter([1.0], [1.0, -self.phi], drive, zi=self.state)
        if abs(self.state[0]) < FLUSH_BELOW:
            self.state[0] = 0.0
        return z


class _Cluster:
    """A cluster of close or defective eigenvalues, as a triangular recursion.

    ``Phi = Q T Q^H`` (T upper triangular; real and ``Q = I`` when the
    block is already triangular, as a cluster of real eigenvalues is in the
    reordered real Schur basis, else the complex Schur form): from the last
    coordinate to the first, each is a scalar recursion (:class:`_Mode`)
    plus the response to its coupling ``sum_{j > i} T_ij z_j`` with the
    ones after it (a second first-order filter); this handles defective
    (Jordan) eigenvalues such as a double integrator. ``run`` gives the
    block's real states ``(k, L)``.
    """

    def __init__(self, phi, gd, g2, x0, u0):
        if np.all(np.abs(np.tril(phi, -1)) <= TRIANGULAR_RTOL * np.max(np.abs(phi))):
            self.tri, self.q = np.triu(phi), None
            gdq, g2q, start = gd, g2, np.asarray(x0, float)
        else:
            self.tri, self.q = linalg.schur(phi, output="complex")
            qh = self.q.conj().T
            gdq, g2q, start = qh @ gd, qh @ g2, qh @ np.asarray(x0, complex)
        k = phi.shape[0]
        self.modes = [_Mode(self.tri[i, i], gdq[i], g2q[i], start[i], u0) for i in range(k)]
        self.coupled = [np.zeros(1, dtype=self.tri.dtype) for _ in range(k)]

    def run(self, u):
        k = self.tri.shape[0]
        z = np.empty((k, u.shape[0]), dtype=self.tri.dtype)
        for i in range(k - 1, -1, -1):
            # z_i[k+1] = T_ii z_i[k] + (Q^H drive_k)_i + sum_{j > i} T_ij z_j[k]
            z[i] = self.modes[i].run(u)
            if i < k - 1:
                extra, self.coupled[i] = signal.lfilter(
                    [0.0, 1.0], [1.0, -self.tri[i, i]], self.tri[i, i + 1:] @ z[i + 1:],
                    zi=self.coupled[i])
                z[i] += extra
                if abs(self.coupled[i][0]) < FLUSH_BELOW:
                    self.coupled[i][0] = 0.0
        return z if self.q is None else (self.q @ z).real


def simulate_with_sensitivities(a, b, c, d, derivs, u, dt, x0, n_x0):
    """Simulate a model and its sensitivity equations, exactly, as one augmented FOH system.

    The augmented system ``[x; x_theta_1; ...]`` has the model's own matrix
    on every diagonal block, so its discretisation is block lower triangular
    with ``Phi`` on the diagonal: ``x_theta_i[k+1] = Phi x_theta_i[k] +
    Phi_i' x[k] + drive_i[k]`` (``_pair_discretisations``). The state is
    simulated first, then all sensitivities together, by the prefix
    recursion (``prefix_recursion``), :data:`SENSITIVITY_CHUNK` samples
    at a time for records longer than twice that; a model with too many states for it (``uses_prefix``)
    or too non-normal (:data:`PREFIX_MAX_TRANSIENT`) runs one
    block-diagonal :func:`simulate` per parameter of its pair system.

    Parameters
    ----------
    a, b, c, d : array_like
        The model's matrices ``A (n, n)``, ``B (n, m)``, ``C (q, n)``,
        ``D (q, m)``, finite and real (as for :func:`simulate`).
    derivs : list or tuple of tuple of ndarray
        Per model parameter, ``(A_theta, B_theta, C_theta, D_theta)``, of
        the shapes of ``A, B, C, D``.
    u : array_like, shape (N, m)
        Inputs at the samples (a 1-D array for a single input).
    dt : float
        Sample interval, > 0.
    x0 : array_like (n,) or None
        Initial state (None: 0).
    n_x0 : int
        Also the sensitivities to the first `n_x0` initial states (last).

    Returns
    -------
    outs : ndarray (N, q)
        The outputs at the samples.
    sens : list of ndarray (N, q)
        Per model parameter, then per initial state, ``dy/dtheta``.

    Raises
    ------
    ValueError, TypeError
        As :func:`simulate` for the matrices, `u`, `dt` and `x0`; for
        `derivs` not a list of four matrices of the shapes of `a`, `b`,
        `c`, `d`, or an `n_x0` not an integer in ``[0, n]`` (naming the
        argument).
    FloatingPointError
        If the response overflows.

    See Also
    --------
    simulate : the outputs alone.
    simulate_with_sensitivities_trusted : the same of arguments already checked.
    unsteady_ss.output_error : the estimator whose Gauss-Newton steps use them.

    Examples
    --------
    ``x' = a x + u``, ``y = x``, at ``a = -1`` after a unit step: ``dy/da``
    at ``t = 1`` is ``1 - 2/e`` (differentiate ``(e^(a t) - 1) / a``):

    >>> import numpy as np
    >>> from unsteady_ss.lti import simulate_with_sensitivities
    >>> one, zero = np.ones((1, 1)), np.zeros((1, 1))
    >>> y, sens = simulate_with_sensitivities(-one, one, one, zero, [(one, zero, zero, zero)],
    ...                                       np.ones((11, 1)), 0.1, None, 0)
    >>> y[-1].round(6), sens[0][-1].round(6), round(1 - 2 / np.e, 6)
    (array([0.632121]), array([0.264241]), 0.264241)
    """
    a, b, c, d = system_matrices(a, b, c, d)
    dt = as_positive_scalar(dt, "dt")
    u, x0 = _inputs_and_start(u, x0, a.shape[0], b.shape[1])
    n_x0 = as_int(n_x0, "n_x0", minimum=0, maximum=a.shape[0])
    as_instance(derivs, "derivs", (list, tuple), "a list of (A, B, C, D) derivatives")
    for i, deriv in enumerate(derivs):
        if len(deriv) != 4 or any(np.shape(x) != m.shape
                                  for x, m in zip(deriv, (a, b, c, d), strict=True)):
            raise ValueError(f"derivs[{i}] must be (A_theta, B_theta, C_theta, D_theta) of the "
                             f"shapes of a, b, c, d; got {[np.shape(x) for x in deriv]}")
    return simulate_with_sensitivities_trusted(a, b, c, d, derivs, u, dt, x0, n_x0)


@single_blas_thread
def simulate_with_sensitivities_trusted(a, b, c, d, derivs, u, dt, x0, n_x0):
    """Simulate a model and its sensitivity equations, trusting its inputs (no checks).

    The kernel of :func:`simulate_with_sensitivities`, for a caller that
    made the arguments itself (the estimators, once per evaluation): it
    checks nothing, and arguments of another form fail in numpy's own terms
    or give wrong numbers.

    Parameters
    ----------
    a, b, c, d : ndarray
        Finite 2-D float arrays ``A (n, n)``, ``B (n, m)``, ``C (q, n)``,
        ``D (q, m)``.
    derivs : list of tuple of ndarray
        Per model parameter, ``(A_theta, B_theta, C_theta, D_theta)`` of
        those shapes.
    u : ndarray, shape (N, m)
        Float inputs at the samples.
    dt : float
        Sample interval, > 0.
    x0 : ndarray (n,) or None
        Float initial state (None: 0).
    n_x0 : int
        Also the sensitivities to the first `n_x0` initial states (last),
        ``0 <= n_x0 <= n``.

    Returns
    -------
    outs : ndarray (N, q)
        The outputs at the samples.
    sens : list of ndarray (N, q)
        Per model parameter, then per initial state, ``dy/dtheta``.

    Raises
    ------
    FloatingPointError
        If the response overflows.

    See Also
    --------
    simulate_with_sensitivities : the same, its arguments checked.

    Examples
    --------
    ``x' = a x + u``, ``y = x`` at ``a = -1``, as for
    :func:`simulate_with_sensitivities` (``dy/da = 1 - 2/e`` at ``t = 1``):

    >>> import numpy as np
    >>> from unsteady_ss.lti import simulate_with_sensitivities_trusted
    >>> one, zero = np.ones((1, 1)), np.zeros((1, 1))
    >>> y, sens = simulate_with_sensitivities_trusted(
    ...     -one, one, one, zero, [(one, zero, zero, zero)], np.ones((11, 1)), 0.1, None, 0)
    >>> sens[0][-1].round(6), round(1 - 2 / np.e, 6)
    (array([0.264241]), 0.264241)
    """
    n, n_samples = a.shape[0], u.shape[0]
    if n == 0:  # a static gain: y_theta = D_theta u
        return u @ d.T, [u @ dd.T for _, _, _, dd in derivs]
    # one pass up to twice the chunk (at most one more doubling step than a
    # chunk's, against a second chunk's whole set of steps)
    chunk = n_samples if n_samples <= 2 * SENSITIVITY_CHUNK else SENSITIVITY_CHUNK
    phi, holds, lower = _pair_discretisations(a, b, derivs, dt)
    powers = _prefix_plan(phi, chunk)
    if powers is None:  # too many states or too non-normal for the prefix recursion
        return _sensitivities_by_pairs(a, b, c, d, derivs, u, dt, x0, n_x0)
    pairs = _input_pairs(u)
    with np.errstate(over="ignore", invalid="ignore"):
        x = _prefix_states(phi, holds, pairs, x0, powers, chunk)
        outs = x.T @ c.T + u @ d.T
        if not derivs and not n_x0:
            return _checked(outs), []
        xs = _chunked_prefix(phi, *_sensitivity_forcing(lower, x, pairs, n_x0), powers,
                             _sensitivity_chunk(n, len(derivs) + n_x0, chunk))  # (n, N, P)
        sens = _checked(_sensitivity_outputs(c, xs, derivs, x, u))  # (q, N, P)
    return _checked(outs), [sens[:, :, i].T for i in range(sens.shape[2])]


#: Samples per pass of the sensitivity equations' prefix recursion: records
#: longer than twice this run chunk by chunk (linear in N), shorter ones in
#: one pass (the Table 1 case's 1201 samples: 0.69 against 0.83 ms, one
#: core, CPU time). Measured on one core, 4
#: sensitivities at 1.2e5 samples: 77 ms against 128 ms for the
#: block-diagonal pairs (4 states), 266 against 527 ms (14 states), results
#: within 4e-13 and 2e-11 of theirs.
SENSITIVITY_CHUNK = 1024

#: States times columns times samples of one pass of the sensitivities'
#: prefix recursion at most (512 KB: it stays in a core's cache): with many
#: states and columns the passes are shorter than SENSITIVITY_CHUNK.
#: Measured on one core, 1201 samples, 14 states and 12 columns: 3.4 ms in
#: passes of 390 samples against 6.2 ms in one; 4 states and 4 columns run
#: in one pass (0.25 ms, against 0.48 ms in passes of 512).
SENSITIVITY_CHUNK_VALUES = 2**16
#: The shortest pass of the sensitivities' prefix recursion (each pass
#: costs a few numpy calls beside its work).
SENSITIVITY_MIN_CHUNK = 64


def _sensitivity_chunk(n, n_cols, chunk):
    """Samples per pass of the sensitivity recursion: `chunk`, or fewer when
    ``n n_cols chunk`` exceeds :data:`SENSITIVITY_CHUNK_VALUES` (twice over)."""
    size = max(SENSITIVITY_MIN_CHUNK, SENSITIVITY_CHUNK_VALUES // max(n * n_cols, 1))
    return chunk if 2 * size >= chunk else size


#: Up to this order the augmented matrix of the whole sensitivity system
#: (``n (1 + p) + 2 m``) is exponentiated at once; above it, each pair
#: system apart (one batched ``expm``). Measured on one core: order 22 (4
#: states, 4 parameters) 20 us at once against 36 us by pairs, order 38 47
#: against 70 us, order 74 (14 states) 234 against 119 us.
JOINT_EXPM_MAX_ORDER = 40


def _pair_discretisations(a, b, derivs, dt):
    """The FOH of the model and, per parameter, the lower block row of its pair system's.

    Pair system i: ``[x; x_theta]' = [[A, 0], [A_i, A]] [x; x_theta] +
    [B; B_i] u`` (:func:`foh_matrices` of it). Returns ``Phi (n, n)``, the
    model's hold ``[G1 - G2, G2] (n, 2m)`` and the lower block rows
    ``[Phi_i', H1_i - H2_i, H2_i] (p, n, n + 2m)``: ``x_theta_i[k+1] = Phi
    x_theta_i[k] + Phi_i' x[k] + (H1_i - H2_i) u_k + H2_i u_{k+1}``. The
    pair systems share the model's block, so they are also the blocks of
    the whole system ``[x; x_theta_1; ...]`` (its matrix is zero between
    different parameters): one ``expm`` of that up to
    :data:`JOINT_EXPM_MAX_ORDER`, else one batched ``expm`` of the pairs.
    The lower block row is linear in ``(A_i, B_i)``, so each parameter's
    derivatives enter scaled down to the size of ``(A, B)`` and its block
    is scaled back up: a large derivative adds no squarings of ``expm``,
    which would cost the model's own ``Phi`` and the others their accuracy.
    """
    n, m = b.shape
    p = len(derivs)
    if p == 0:
        phi, g1, g2 = _foh_matrices(a, b, dt)
        return phi, np.hstack([g1 - g2, g2]), np.zeros((0, n, n + 2 * m))
    joint = n * (1 + p) + 2 * m <= JOINT_EXPM_MAX_ORDER
    width = n * (1 + p) if joint else 2 * n  # the states of the exponentiated system
    das, dbs = np.stack([da for da, _, _, _ in derivs]), np.stack([db for _, db, _, _ in derivs])
    model_size = max(np.abs(a).sum(axis=1).max() + np.abs(b).sum(axis=1).max(), 1e-300)
    scales = np.maximum(1.0, (np.abs(das).sum(axis=2).max(axis=1)
                              + np.abs(dbs).sum(axis=2).max(axis=1)) / model_size)
    big = np.zeros((1 if joint else p, width + 2 * m, width + 2 * m))
    big[:, :n, :n] = a * dt
    big[:, :n, width:width + m] = b * dt
    # the lower block rows, one (n, width + 2m) block per parameter (views of `big`)
    rows = big[0, n:width].reshape(p, n, width + 2 * m) if joint else big[:, n:2 * n]
    step = (dt / scales)[:, None, None]
    rows[:, :, :n] = das * step  # x_theta' = A x_theta + A_theta x + B_theta u
    rows[:, :, width:width + m] = dbs * step
    a_dt = a * dt
    for i in range(p):
        column = n * (i + 1) if joint else n
        rows[i, :, column:column + n] = a_dt
    big[:, width:width + m, width + m:] = np.eye(m)
    e = _expm(big)
    phi, g1, g2 = e[0, :n, :n], e[0, :n, width:width + m], e[0, :n, width + m:]
    lower = e[0, n:width].reshape(p, n, width + 2 * m) if joint else e[:, n:2 * n]
    lower = np.concatenate([lower[:, :, :n], lower[:, :, width:width + m]
                            - lower[:, :, width + m:], lower[:, :, width + m:]], axis=2)
    return phi, np.hstack([g1 - g2, g2]), lower * scales[:, None, None]


def _sensitivity_forcing(lower, x, pairs, n_x0):
    """Forcing ``(n, N, P)`` and start ``(n, P)`` of the sensitivity states.

    Model parameters: ``Phi_i' x_k + (H1_i - H2_i) u_k + H2_i u_{k+1}``
    from rest; initial states: no forcing, the start ``e_i``.
    """
    n, n_samples = x.shape
    p_model = lower.shape[0]
    # all parameters in one product, (N, n + 2m) @ (n, n + 2m, p): already (n, N, p)
    driven = np.matmul(np.vstack([x, pairs]).T, lower.transpose(1, 2, 0))
    forcing = driven if not n_x0 else np.concatenate(
        [driven, np.zeros((n, n_samples, n_x0))], axis=2)
    start = np.zeros((n, p_model + n_x0))
    start[:n_x0, p_model:] = np.eye(n_x0)
    return forcing, start


def _sensitivity_outputs(c, xs, derivs, x, u):
    """``y_theta = C x_theta + C_theta x + D_theta u`` for all columns, ``(q, N, P)``."""
    n, n_samples, n_cols = xs.shape
    sens = (c @ xs.reshape(n, n_samples * n_cols)).reshape(-1, n_samples, n_cols)
    if derivs:
        direct = np.stack([np.hstack([dc, dd]) for _, _, dc, dd in derivs])  # (p, q, n + m)
        # (N, n + m) @ (q, n + m, p): already (q, N, p)
        sens[:, :, :len(derivs)] += np.matmul(np.vstack([x, u.T]).T, direct.transpose(1, 2, 0))
    return sens


def _chunked_prefix(phi, forcing, start, powers, chunk):
    """``prefix_recursion`` over records of any length, `chunk` samples at a time.

    Each chunk starts from the state after the previous one's last sample,
    ``Phi z + f`` (one step of the recursion itself), so the work is
    ``n^2 N log2(chunk)``, linear in N; `powers` are those for `chunk` (a
    shorter last chunk uses the first of them).
    """
    n_samples = forcing.shape[1]
    if n_samples <= chunk:
        return prefix_recursion(phi, forcing, start, powers)
    z = np.empty_like(forcing)
    for lo in range(0, n_samples, chunk):
        hi = min(lo + chunk, n_samples)
        z[:, lo:hi] = prefix_recursion(phi, forcing[:, lo:hi], start, powers)
        start = phi @ z[:, hi - 1] + forcing[:, hi - 1]  # z at the next chunk's first sample
    return z


def prefix_recursion(phi, forcing, start, powers=None):
    """Compute ``z_{k+1} = Phi z_k + f_k`` (``z_0 = start``) at all samples and columns at once.

    The recursion unrolled, ``z_k = Phi^k z_0 + sum_{j<k} Phi^{k-1-j} f_j``,
    is an inclusive prefix sum under the operator ``Phi``, computed by
    recursive doubling (Hillis & Steele, "Data parallel algorithms", Comm.
    ACM 29(12), 1986): after step ``d = 1, 2, 4, ...`` every sample holds
    the sum of its last ``2d`` terms, so ``ceil(log2 N)`` steps of one
    ``(n, n)`` matrix product over the whole record finish it. O(n^2 N log
    N) work in a few BLAS calls, in real arithmetic, instead of N
    Python-level steps; exact in exact arithmetic. Its rounding grows with
    the norms of the powers ``Phi^(2^j)`` (a strongly non-normal ``Phi``
    loses accuracy where a step-by-step recursion would not: the
    simulators send such models to their block-diagonal path,
    :data:`PREFIX_MAX_TRANSIENT`).

    Parameters
    ----------
    phi : ndarray (n, n)
        The transition matrix.
    forcing : ndarray (n, N, P)
        ``f_k`` of each column (the last sample's is not used).
    start : ndarray (n, P)
        ``z_0`` of each column.
    powers : list of ndarray, optional
        ``_prefix_powers`` of `phi` for N or more samples (computed if
        not given). The arrays are the simulators' own, of consistent
        shapes: not checked.

    Returns
    -------
    ndarray (n, N, P)
        Where the recursion overflows, infinite or NaN values (no warning).

    See Also
    --------
    simulate : the first-order-hold simulator built on it.

    Examples
    --------
    ``z_{k+1} = 0.5 z_k + 1`` from 0, against its closed form ``2 (1 - 0.5^k)``:

    >>> import numpy as np
    >>> from unsteady_ss.lti import prefix_recursion
    >>> z = prefix_recursion(np.array([[0.5]]), np.ones((1, 5, 1)), np.zeros((1, 1)))
    >>> z[0, :, 0], 2 * (1 - 0.5 ** np.arange(5))
    (array([0.   , 1.   , 1.5  , 1.75 , 1.875]), array([0.   , 1.   , 1.5  , 1.75 , 1.875]))
    """
    n, n_samples, n_cols = forcing.shape
    z = np.empty_like(forcing)
    if z.size == 0:
        return z
    z[:, 0] = start
    z[:, 1:] = forcing[:, :-1]  # z_k starts as f_{k-1}: the newest term of its sum
    powers = _prefix_powers(phi, n_samples) if powers is None else powers
    with np.errstate(over="ignore", invalid="ignore"):
        for j, power in enumerate(powers):
            shift = 1 << j
            if shift >= n_samples:  # powers given for a longer record
                break
            # add Phi^shift times the partial sum ``shift`` samples back (read before written)
            z[:, shift:] += (power @ z[:, :-shift].reshape(n, -1)).reshape(n, -1, n_cols)
    return z


def _sensitivities_by_pairs(a, b, c, d, derivs, u, dt, x0, n_x0):
    """:func:`simulate_with_sensitivities` for long records, one :func:`simulate` per parameter.

    Parameter i: the exact pair system ``[x; x_theta]' = [[A, 0], [A_theta,
    A]] [x; x_theta] + [B; B_theta] u``, ``y_theta = [C_theta, C] [x;
    x_theta] + D_theta u``; initial state i: ``y = C e^{At} e_i``.
    """
    n = a.shape[0]
    outs = _simulate(a, b, c, d, u, dt, x0)
    start = np.zeros(2 * n) if x0 is None else np.concatenate([x0, np.zeros(n)])
    sens = []
    for da, db, dc, dd in derivs:
        pair_a = np.block([[a, np.zeros_like(a)], [da, a]])  # x_theta' = A x_theta + A_theta x + B_theta u
        sens.append(_simulate(pair_a, np.vstack([b, db]), np.hstack([dc, c]), dd, u, dt, start))
    for i in range(n_x0):
        e = np.zeros(n)
        e[i] = 1.0
        sens.append(_simulate(a, np.zeros_like(b), c, np.zeros_like(d), np.zeros_like(u), dt, e))
    return outs, sens
