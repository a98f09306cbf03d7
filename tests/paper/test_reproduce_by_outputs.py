"""The main job writes Tables 1 and 2 by output set and the identifiability study."""

import json

from unsteady_ss.paper import experiment as ex
from unsteady_ss.paper import reproduce as reproduce_module
from unsteady_ss.paper.reference_data import PAPER_TABLE1


def test_results_json_has_the_tables_by_outputs_and_the_study(produced):
    out, _, _ = produced
    data = json.loads((out / "results.json").read_text())
    assert list(data["table1_by_outputs"]) == list(ex.OUTPUT_SETS)
    assert list(data["table2_by_outputs"]) == list(ex.OUTPUT_SETS)
    # "table1" / "table2" are the set judged the paper's
    assert data["table1"] == data["table1_by_outputs"][",".join(ex.PAPER_OUTPUTS)]
    assert data["table2"] == data["table2_by_outputs"][",".join(ex.PAPER_OUTPUTS)]
    study = data["unsteady_identifiability"]
    assert study["seeds"] == reproduce_module.IDENTIFIABILITY_SEEDS
    kinds = {key.split("/")[0] for key in study["cases"]}
    assert kinds == set(ex.INPUT_KINDS)
    assert {key.split("/")[1] for key in study["cases"]} == {"noise x1", "noise x0.2"}
    assert study["many_parameters"]["success"] == 1
    assert study["many_parameters"]["max_error"] < 1e-8
    assert study["design"]["kind"] in ("3211", "doublet")


def test_tables_md_shows_every_output_set_beside_the_paper(produced):
    out, _, _ = produced
    md = (out / "tables.md").read_text()
    assert "# Tables 1 and 2 by measured output set" in md
    for key in ex.OUTPUT_SETS:
        assert key in md
    for name, (_, paper, std) in PAPER_TABLE1.items():
        assert f"| {name} | " in md and f"{paper:.3f} +- {std:.3f}" in md
    text = (out / "identifiability.md").read_text()
    assert "Ds-optimal" in text and "12 parameters" in text
