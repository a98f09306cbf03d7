"""The frequency output error's kernels against independent computations.

References: numpy's ``linalg.solve`` of ``(j omega I - A) x = b`` frequency
by frequency (the resolvent columns the state-space path gets from one
Schur form and grouped back substitutions, at the start's point too);
numpy's ``linalg.lstsq`` and ``linalg.pinv`` (the LAPACK routines the
kernels call without numpy's wrappers); the public ``FrequencyData``
constructor (the record ``fourier_transform`` freezes without its checks).
"""

import control
import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.identification import _fourier
from unsteady_ss.identification import _frequency_estimator as fe

T = np.arange(0.0, 20.0, 0.025)
OMEGA = np.arange(6, 70) * 2 * np.pi / (T.size * 0.025)
NAMES = ["Cmq", "Czde", "wing_lift_slope", "h"]
OUTPUTS = ["alpha", "q", "n_z"]


def _lag_chain(n=6, rate=2.0):
    """A defective ``A`` (a lag chain: one eigenvalue ``-rate`` n times) plus a coupling."""
    a = -rate * np.eye(n) + np.diag(np.ones(n - 1), 1)
    a[-1, 0] = 0.3
    return a


@pytest.mark.parametrize("groups", [1, 3])
def test_grouped_back_substitution_is_the_frequency_by_frequency_solve(groups):
    # the Schur form of a defective matrix (a lag chain), columns shared by every shift
    # (groups, 1) and columns of their own shift (1, C): numpy's solve of each system
    a = _lag_chain()
    t, z = fe._schur(a)
    shift = 1j * np.linspace(0.1, 12.0, 9)
    rng = np.random.default_rng(0)
    shared = rng.standard_normal((a.shape[0], groups, 1)) + 1j * rng.standard_normal(
        (a.shape[0], groups, 1))
    own = rng.standard_normal((a.shape[0], 1, shift.size)) + 0j
    for rhs in (shared, own):
        y = fe._back_substitution(t, shift, rhs)
        assert y.shape == (a.shape[0], rhs.shape[1], shift.size)
        for g in range(rhs.shape[1]):
            for c, s in enumerate(shift):
                ref = np.linalg.solve(s * np.eye(a.shape[0]) - t, rhs[:, g, c % rhs.shape[2]])
                np.testing.assert_allclose(y[:, g, c], ref, rtol=0, atol=1e-12 * np.abs(ref).max())


def _aircraft_problem():
    model = us.LongitudinalModel(us.navion(), "unsteady")
    builder = model.builder(NAMES)
    u = np.where(T <= 16.0, us.frequency_sweep(T, (0.5, 12.0), np.deg2rad(1.0),
                                               method="logarithmic"), 0.0)
    y = control.forced_response(model.statespace(OUTPUTS), T, u).outputs
    data = us.fourier_transform(us.FlightData(T, {"elevator": u}, dict(zip(OUTPUTS, y))), OMEGA)
    return builder, data


def test_the_start_is_solved_for_the_cover_rows_as_numpy_solves_each_frequency():
    # the affine form set up before the start's point: its X = R B U and W's rows C R e_i
    # (i the equations the parameters change) from one back substitution, against numpy's
    # solve of (j omega I - A) [x, r_i] = [B U, e_i] at each frequency of the built model
    builder, data = _aircraft_problem()
    theta = np.array([0.8 * v for v in builder.values().values()])
    plain = fe._OutputModel(builder, NAMES, [data], OUTPUTS)
    first, derivs = plain.derivatives(theta)
    plain.check(first)
    plain.keep(first)
    model = fe._StateSpaceModel(plain, first, theta, derivs)
    model.assume_affine(theta)
    _, x, (cover, w) = model._solve(theta)
    assert cover is not None and 0 < cover.size <= len(OUTPUTS)  # the cover path, from the start
    a, b, c = (np.asarray(m) for m in (first.A, first.B, first.C))
    rows = [list(first.output_labels).index(k) for k in OUTPUTS]
    u = data.inputs["elevator"]
    for k, omega in enumerate(data.omega):
        m = 1j * omega * np.eye(a.shape[0]) - a
        ref = np.linalg.solve(m, np.column_stack([b[:, 0] * u[k], np.eye(a.shape[0])[:, cover]]))
        np.testing.assert_allclose(x[:, k], ref[:, 0], rtol=0,
                                   atol=1e-10 * np.abs(ref[:, 0]).max())
        np.testing.assert_allclose(w[:, :, k], (c[rows] @ ref[:, 1:]).T, rtol=0,
                                   atol=1e-10 * np.abs(c[rows] @ ref[:, 1:]).max())
    assert plain.builds == 1  # the stated derivatives' call alone


def test_the_step_and_the_whitening_are_numpys_lstsq_and_pinv():
    # reference: numpy's lstsq (rcond=None; a singular matrix's minimum-norm solution) and
    # pinv (L^H L = S^+, the rows the rank of S)
    rng = np.random.default_rng(1)
    q = rng.standard_normal((6, 6))
    regular = q @ q.T
    singular = q[:, :4] @ q[:, :4].T  # rank 4: lstsq's minimum-norm solution
    g = rng.standard_normal(6)
    for m in (regular, singular):
        np.testing.assert_allclose(fe._least_squares(m, g), np.linalg.lstsq(m, g, rcond=None)[0],
                                   rtol=1e-12, atol=1e-12 * np.abs(np.linalg.pinv(m) @ g).max())
    v = rng.standard_normal((3, 50)) + 1j * rng.standard_normal((3, 50))
    unitary = np.linalg.qr(v[:, :3])[0]
    rank_two = unitary @ np.diag([2.0, 1.0, 0.0]) @ unitary.conj().T  # an output fitted exactly
    for s in (v @ v.conj().T / 50, rank_two):
        white = fe._whitening(s)
        assert white.shape[0] == np.linalg.matrix_rank(s, hermitian=True)
        np.testing.assert_allclose(white.conj().T @ white, np.linalg.pinv(s, hermitian=True),
                                   rtol=1e-12, atol=1e-12)


def test_the_transform_record_is_the_public_constructors():
    # reference: the record made by FrequencyData's own constructor from the same arrays
    _, data = _aircraft_problem()
    again = us.FrequencyData(np.array(data.omega),
                             {k: np.array(v) for k, v in data.inputs.items()},
                             {k: np.array(v) for k, v in data.outputs.items()})
    assert data == again
    assert not data.omega.flags.writeable and not data.outputs["q"].flags.writeable
    with pytest.raises(TypeError):
        data.outputs["q"] = data.outputs["alpha"]
    # the kept grid plan: the sums are numpy's FFT bins, for any record on the grid
    x = np.random.default_rng(2).standard_normal((2, T.size))
    bins = np.rint(OMEGA * T.size * 0.025 / (2 * np.pi)).astype(int)
    np.testing.assert_allclose(_fourier.sampled_sums(x, 0.025, OMEGA),
                               np.fft.rfft(x)[:, bins], rtol=0, atol=1e-12 * np.abs(x).sum())


def test_the_distinct_frequencies_are_numpys_unique():
    # reference: numpy's unique with its inverse, for manoeuvres on one grid and on others
    a, b = np.linspace(1.0, 5.0, 9), np.linspace(0.5, 4.5, 9)
    for grids in ([a, a.copy(), a.copy()], [a, b], [b]):
        got, where = fe._distinct(grids)
        ref, inverse = np.unique(np.concatenate(grids), return_inverse=True)
        np.testing.assert_array_equal(got, ref)
        np.testing.assert_array_equal(where, inverse)
