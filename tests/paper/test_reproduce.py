"""Tests of the main job (``unsteady-ss reproduce``) and its plots."""

import json
import subprocess
import sys

import control
import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from unsteady_ss import cli  # noqa: E402
from unsteady_ss.aircraft import AERODYNAMICS  # noqa: E402
from unsteady_ss.paper import reproduce as reproduce_module  # noqa: E402
from unsteady_ss.paper.figures import fig3_data, jones_fehlner_indicial_data  # noqa: E402
from unsteady_ss.paper.results import Results, results_document  # noqa: E402
from unsteady_ss.paper.plotting import (  # noqa: E402
    line_by_gid,
    plot_fig3,
    plot_jones_fehlner_indicial,
)


def test_reproduce_writes_every_file(produced):
    out, _, messages = produced
    names = {p.name for p in out.iterdir()}
    assert {"fig3.png", "jones_fehlner_indicial.png", "constants.md", "constants.csv",
            "results.json", "fig5.png", "fig5_error_vs_order.png", "fig6.png",
            "fig6_time.png"} <= names
    assert not [n for n in names if n.endswith(".tmp")]
    for png in ("fig3.png", "jones_fehlner_indicial.png"):
        assert (out / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert any("Fig. 3" in m for m in messages)


def test_results_json_keys(produced):
    out, results, _ = produced
    data = json.loads((out / "results.json").read_text())
    assert isinstance(results, Results)  # the record; results.json is its document
    assert data == json.loads(json.dumps(results_document(results)))
    assert results.fig6["unsteady"].sys.nstates == data["fig6"]["models"]["unsteady"]["nstates"]
    assert set(data["fig3"]["curves"]) == {"3", "6"}
    assert len(data["fig3"]["s"]) == len(data["fig3"]["curves"]["6"]["eq12"])
    for label in ("paper", "fitted"):
        row = data["constants"][label]
        assert set("abfgh") <= set(row)
        assert set(row["errors"]) == {"tail_lift", "downwash"}
    assert data["constants"]["paper"]["a"] == 0.299
    # The fitted f is computed, not copied: it carries more digits than printed.
    assert data["constants"]["fitted"]["f"] != 1.2402
    assert data["constants"]["fitted"]["f"] == pytest.approx(1.2402, abs=5e-5)
    fig5 = data["fig5"]
    assert set(fig5["methods"]) == {"eq17", "indicial", "statespace", "delay", "delay_pade"}
    assert len(fig5["methods"]["eq17"]["A"]) == len(fig5["omega"])
    assert fig5["statespace"]["max_error"] < 0.01 and fig5["statespace"]["order"] >= 3
    fig6 = data["fig6"]
    assert list(fig6["models"]) == list(AERODYNAMICS)
    for key in ("unsteady", "quasisteady"):
        model = fig6["models"][key]
        assert len(model["magnitude"]) == len(model["phase_deg"]) == len(fig6["omega"])
        assert any(m["name"] == "short period" for m in model["modes"]["modes"])
    assert fig6["verification"]["statespace_vs_exact"] < 0.015


def test_results_json_modes_complete(produced):
    # The complete Navion (navion("complete")) for every aerodynamics option,
    # beside Nelson's (1998, Ch. 4) published modes: the alpha-dot model (his
    # model's structure) within 3 % in frequency and 12 % in damping.
    out, _, _ = produced
    modes = json.loads((out / "results.json").read_text())["modes_complete"]
    assert set(modes["models"]) == {"unsteady", "quasisteady", "quasisteady_alpha_dot"}
    for by_name in modes["models"].values():
        assert set(by_name) == {"short period", "phugoid"}
        assert all(m["damping_ratio"] > 0 for m in by_name.values())
    assert modes["published"]["short period"]["eigenvalue"]["real"] == -2.51
    for name, ref in modes["published"].items():
        mode = modes["models"]["quasisteady_alpha_dot"][name]
        assert mode["natural_frequency"] == pytest.approx(ref["natural_frequency"], rel=0.03)
        assert mode["damping_ratio"] == pytest.approx(ref["damping_ratio"], rel=0.12)


def test_constants_table_files(produced):
    out, _, _ = produced
    md = (out / "constants.md").read_text()
    assert "| paper | 0.2990 | 0.8240 | 1.2402 | 0.6170 | 0.0706 |" in md
    csv = (out / "constants.csv").read_text().splitlines()
    assert csv[0].startswith("set,a,b,f,g,h") and len(csv) == 4


def test_reproduce_refuses_a_non_empty_folder(tmp_path):
    (tmp_path / "keep.txt").write_text("x")
    with pytest.raises(ValueError, match="is not empty; use --force"):
        reproduce_module.reproduce(tmp_path, log=lambda m: None)
    assert cli.main(["reproduce", "--out", str(tmp_path)]) == 2
    (tmp_path / "file").write_text("x")
    with pytest.raises(ValueError, match="out must be a folder"):
        reproduce_module.reproduce(tmp_path / "file", log=lambda m: None)


def test_command_line_help(capsys):
    # `python -m unsteady_ss.cli` in a process of its own (the module's entry
    # point); the subcommand's help from the same parser, in this process
    done = subprocess.run([sys.executable, "-m", "unsteady_ss.cli", "--help"], capture_output=True,
                          text=True, check=True)
    assert "reproduce" in done.stdout
    assert cli.main(["reproduce", "--help"]) == 0
    help_text = capsys.readouterr().out
    assert "--out DIR" in help_text and "--force" in help_text


def test_plots_label_axes_and_return_what_they_drew():
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots()
    drawn = plot_fig3(fig3_data(n_points=41), ax=ax)
    assert isinstance(drawn, control.ControlPlot)
    assert drawn.axes[0, 0] is ax and len(drawn.lines[0, 0]) == 6 and drawn.figure is fig
    assert "half-chords" in ax.get_xlabel() and ax.get_ylabel()
    plt.close(fig)
    fig, axes = plt.subplots(1, 3)
    drawn = plot_jones_fehlner_indicial(jones_fehlner_indicial_data(n_points=121), ax=axes)
    assert all(a.get_xlabel() and a.get_ylabel() and a.get_title() for a in axes)
    assert "7.29" in axes[2].get_title()
    assert drawn.lines.shape == (1, 3)
    y = line_by_gid(drawn, "downwash_exact").get_ydata()
    assert np.isnan(y).any()  # clipped near the singularity, not drawn through it
    plt.close(fig)


def test_results_json_follows_the_documented_schema(produced):
    out, _, _ = produced
    data = json.loads((out / "results.json").read_text())
    assert reproduce_module.validate_results(data) == []
    # and the validator does catch violations
    broken = json.loads((out / "results.json").read_text())
    del broken["fig5"]["omega"]
    broken["table1"]["unsteady_on_unsteady"]["Cmq"]["std"] = "small"
    problems = reproduce_module.validate_results(broken)
    assert any("fig5: missing key 'omega'" in p for p in problems)
    assert any("Cmq.std: expected a number" in p for p in problems)


def test_monte_carlo_flag_is_validated():
    assert cli.main(["reproduce", "--out", "/nonexistent/x", "--monte-carlo", "-1"]) == 2


def test_monte_carlo_flag_above_the_limit_is_a_usage_error_naming_the_flag(tmp_path, capsys):
    # was: refused only by reproduce(), as "monte_carlo_runs must be <= 10000",
    # a name the command line does not have
    limit = reproduce_module.MAX_MONTE_CARLO_RUNS
    out = tmp_path / "out"
    assert cli.main(["reproduce", "--out", str(out), "--monte-carlo", str(limit + 1)]) == 2
    err = capsys.readouterr().err
    assert f"--monte-carlo: expected an integer from 0 to {limit}; got {limit + 1}" in err
    assert not out.exists()


def test_the_monte_carlo_step_writes_the_study_s_table(tmp_path, monkeypatch, capsys):
    # through reproduce(monte_carlo_runs=2), the job reduced to its Monte-Carlo step (the
    # others take some 13 s); the reference: the same study run serially in this process
    from unsteady_ss.paper.experiment import monte_carlo

    steps = {}

    def run(out, log, runs):
        steps["rows"] = reproduce_module._monte_carlo_step(out, log, runs)
        return {}

    monkeypatch.setattr(reproduce_module, "_run", run)
    messages = []
    reproduce_module.reproduce(tmp_path / "out", monte_carlo_runs=2, log=messages.append)
    assert any(m.startswith("Monte Carlo: 2 seeds x 3 inputs") for m in messages)
    assert "Monte Carlo: 2/2 estimates" in capsys.readouterr().err  # progress=True, no tty
    serial = monte_carlo(range(2), input_kinds=("pulse", "doublet", "3211"), workers=0,
                         progress=False)
    assert sorted(steps["rows"]) == sorted(f"{c}/{k}" for c, k in serial.results)
    lines = (tmp_path / "out" / "monte_carlo.md").read_text().splitlines()
    assert lines[0] == "# Monte Carlo: bias against standard deviation"
    assert lines[-1] == f"failed runs: {len(serial.failed)}"
    table = [[cell.strip() for cell in line.strip("|").split("|")] for line in lines[4:-2]]
    expected = [(case, kind, name, v) for (case, kind), result in serial.results.items()
                for name, v in result.summary.items()]
    assert len(table) == len(expected) > 0
    for row, (case, kind, name, v) in zip(table, expected):
        assert row[:3] == [case, kind, name]
        assert [float(x) for x in row[3:8]] == pytest.approx(
            [v.true, v.mean, v.bias, v.sample_std, v.mean_cr_std], abs=6e-4)
        assert int(row[8]) == v.n
