"""Tables 1 and 2 by measured output set (issue 11, item 2), against the paper's tables."""

import dataclasses

import numpy as np
import pytest

import unsteady_ss as us
from unsteady_ss.paper import experiment as ex
from unsteady_ss.paper.reference_data import PAPER_TABLE1, PAPER_TABLE2

AC = us.navion()
FITS = us.fit_aerodynamics(AC)


@pytest.fixture(scope="module")
def tables():
    return ex.tables_by_outputs(fits=FITS)


def test_simulated_outputs_share_their_noise_across_output_sets():
    four = ex.simulate_flight_data(AC, input_kind="3211", fits=FITS)
    three = ex.simulate_flight_data(AC, input_kind="3211", fits=FITS, outputs=ex.PAPER_OUTPUTS)
    assert list(four.outputs) == list(ex.MEASURED_OUTPUTS)
    assert list(three.outputs) == ["alpha", "q", "a_z"]
    for k in ("alpha", "q"):
        assert np.array_equal(four.outputs[k], three.outputs[k])


def test_accelerometer_noise_has_its_stated_size():
    outputs = ("a_z", "n_z")
    clean = ex.simulate_flight_data(AC, input_kind="3211", fits=FITS, outputs=outputs,
                                    noise_std={k: 0.0 for k in outputs})
    noisy = ex.simulate_flight_data(AC, input_kind="3211", fits=FITS, outputs=outputs)
    sys = us.longitudinal_model(AC, "unsteady", fits=FITS)
    y = us.simulate(np.asarray(sys.A), np.asarray(sys.B), np.asarray(sys.C), np.asarray(sys.D),
                    clean.inputs["elevator"][:, None], clean.dt)
    assert np.allclose(clean.outputs["a_z"], y[:, list(sys.output_labels).index("a_z")],
                       rtol=0, atol=1e-15)
    for k in outputs:
        # sample std of 1201 normal draws: within 10 % of the stated one (4.9 sigma)
        scatter = np.std(noisy.outputs[k] - clean.outputs[k], ddof=1)
        assert scatter == pytest.approx(ex.ACCELEROMETER_NOISE_STD[k], rel=0.1)


def _values(table):
    """A Table1 as plain data: case -> parameter -> its row's fields (records compare by identity)."""
    return {f.name: {k: dataclasses.astuple(row) for k, row in getattr(table, f.name).items()}
            for f in dataclasses.fields(table)}


def test_table_of_each_set_has_the_shape_of_table1(tables):
    assert list(tables.table1_by_outputs) == list(ex.OUTPUT_SETS)
    today = ex.table1(fits=FITS)  # the default set: u, alpha, q, theta
    assert _values(tables.table1_by_outputs["u,alpha,q,theta"]) == _values(today.table1)
    got2 = tables.table2_by_outputs["u,alpha,q,theta"]
    assert (got2.parameters, got2.correlation) == (today.table2.parameters,
                                                   today.table2.correlation)
    paper = ex.table1(fits=FITS, outputs=ex.PAPER_OUTPUTS)
    assert _values(tables.table1_by_outputs[",".join(ex.PAPER_OUTPUTS)]) == _values(paper.table1)
    assert paper.outputs == ex.PAPER_OUTPUTS and set(paper.runs) == set(ex.CASES)
    # the tables by set are read-only mappings of the records' own tables, as .tables is
    assert tables.table2_by_outputs["u,alpha,q,theta"] is tables.tables["u,alpha,q,theta"].table2
    with pytest.raises(TypeError, match="read-only"):
        tables.table1_by_outputs["u,alpha,q,theta"] = today.table1
    for key, table in tables.table1_by_outputs.items():
        assert [f.name for f in dataclasses.fields(table)] == list(ex.CASES), key
        for f in dataclasses.fields(table):
            case = getattr(table, f.name)
            assert set(case) == set(ex.TABLE1_PARAMETERS)
            assert all(isinstance(row, ex.Table1Row) for row in case.values())
    frame = tables.to_pandas()  # one row per set, case and parameter
    assert frame.shape == (len(ex.OUTPUT_SETS) * len(ex.CASES) * 4, 4)
    assert frame.loc[("alpha,q,a_z", "quasisteady_on_unsteady", "Cmq"), "estimate"] == \
        paper.table1.quasisteady_on_unsteady["Cmq"].estimate


def _bias_ratio(table, name):
    true, paper, _ = PAPER_TABLE1[name]
    return (table.quasisteady_on_unsteady[name].estimate - true) / (paper - true)


def test_with_normal_acceleration_the_biases_are_the_papers(tables):
    # Wells & Queijo Table 1: measured with a_z the quasi-steady biases are about the paper's
    # (ratio 1); without a_z those of CLa_t, Czde and Cmde are half the paper's or less
    with_az = tables.table1_by_outputs[",".join(ex.PAPER_OUTPUTS)]
    without = tables.table1_by_outputs["u,alpha,q,theta"]
    for name, (low, high) in {"CLa_t": (0.9, 1.1), "Cmq": (0.7, 1.1), "Czde": (0.9, 1.15),
                              "Cmde": (1.1, 1.45)}.items():
        assert low < _bias_ratio(with_az, name) < high, name
    for name in ("CLa_t", "Czde", "Cmde"):
        assert abs(_bias_ratio(with_az, name) - 1) < abs(_bias_ratio(without, name) - 1)
    # the paper's tiny std of C_zde (0.010) needs a_z: 0.033 without it
    assert with_az.quasisteady_on_unsteady["Czde"].std == pytest.approx(0.010, abs=0.002)
    assert without.quasisteady_on_unsteady["Czde"].std > 0.025


def test_with_normal_acceleration_the_czde_correlations_approach_the_papers(tables):
    # Table 2: C_zde nearly uncorrelated with C_mq, C_mde (-0.059, 0.039)
    names = list(PAPER_TABLE1)
    i, j, k = names.index("Czde"), names.index("Cmq"), names.index("Cmde")
    with_az = np.asarray(tables.table2_by_outputs[",".join(ex.PAPER_OUTPUTS)].correlation)
    without = np.asarray(tables.table2_by_outputs["u,alpha,q,theta"].correlation)
    for a, b in ((i, j), (i, k)):
        assert abs(with_az[a, b] - PAPER_TABLE2[a][b]) < abs(without[a, b] - PAPER_TABLE2[a][b])
        assert abs(with_az[a, b]) < 0.3


@pytest.mark.parametrize("call, error, match", [
    (lambda: ex.simulate_flight_data(AC, outputs="alpha"), TypeError, "outputs must be"),
    (lambda: ex.simulate_flight_data(AC, outputs=["alpha", "CL_w"]), ValueError,
     "outputs must be one of"),
    (lambda: ex.simulate_flight_data(AC, outputs=["q", "q"]), ValueError,
     r"outputs must be distinct: outputs names \['q'\] more than once"),
    (lambda: ex.simulate_flight_data(AC, outputs=["q"], noise_std={"alpha": 0.1}), ValueError,
     "noise_std must give the outputs"),
    (lambda: ex.simulate_flight_data(AC, elevator=1.0), TypeError, "elevator must be"),
    (lambda: ex.simulate_flight_data(AC, elevator=lambda t: t[:3]), ValueError,
     "one value per sample"),
    (lambda: ex.tables_by_outputs(output_sets="alpha"), TypeError, "output_sets must be"),
])
def test_output_set_arguments_are_named_in_the_error(call, error, match):
    with pytest.raises(error, match=match):
        call()
