"""The models among python-control's own operations: interconnect, feedback, c2d, plots.

Independent references: python-control 0.10.2 itself (its unused-signal
warning of ``control.interconnect``, its refusal of a ``.`` in a system
name, the suffixes it appends: ``$sampled``, ``$indexed``, the state names
``<system>_<state>`` of an interconnection) and ``control.feedback``, a
second construction of the same closed loop.
"""

import warnings

import control
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import unsteady_ss as us  # noqa: E402
from unsteady_ss.aircraft import SYSTEM_NAME_RESERVED, system_name  # noqa: E402

CESSNA = us.navion().replace(name="Cessna 172 (approx.)")
GAIN = 0.2  # pitch damper [rad of elevator per rad/s of q]


def _damper():
    """``elevator = GAIN q + command``: a pitch damper with a command input."""
    return control.ss([], [], [], [[GAIN, 1.0]], inputs=["q", "command"], outputs=["elevator"],
                      name="damper")


def _damped(plant, outputs):
    return control.interconnect([plant, _damper()], inplist=["command"], outlist=outputs,
                                inputs=["command"], outputs=outputs)


def test_interconnect_of_the_every_output_model_warns_of_each_unused_output():
    # the default model has every output (10); a loop that uses q alone leaves 9
    plant = us.longitudinal_model(us.navion(), "quasisteady")
    assert plant.output_labels == list(us.OUTPUT_UNITS)
    with pytest.warns(UserWarning, match="Unused output") as caught:
        _damped(plant, ["q"])
    message = str(caught[0].message)
    unused = [o for o in plant.output_labels if o != "q"]
    assert all(f"{plant.name}.{o}" in message for o in unused)
    assert f"{plant.name}.q;" not in message and not message.endswith(f"{plant.name}.q")


@pytest.mark.parametrize("aerodynamics", ["quasisteady", "unsteady"])
def test_a_plant_with_its_loop_outputs_interconnects_without_a_warning(aerodynamics):
    plant = us.longitudinal_model(us.navion(), aerodynamics, outputs=["q"])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        closed = _damped(plant, ["q"])
    # reference: control.feedback of the same loop (positive feedback of GAIN q)
    reference = control.feedback(plant, control.ss([], [], [], [[GAIN]]), sign=1)
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(closed.A)),
                               np.sort_complex(np.linalg.eigvals(reference.A)), rtol=1e-9)


def test_the_every_output_model_interconnects_without_a_warning_when_it_keeps_them():
    plant = us.longitudinal_model(us.navion(), "quasisteady")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        closed = _damped(plant, list(plant.output_labels))
    assert closed.output_labels == plant.output_labels


def test_a_display_name_gives_one_system_name():
    model = us.LongitudinalModel(CESSNA, "quasisteady")
    assert model.display_name == "Cessna 172 (approx.) quasisteady"
    assert model.name == "Cessna 172 (approx_) quasisteady" == system_name(model.display_name)
    sys = model.statespace(outputs=["q", "n_z"])
    assert sys.name == model.name
    # python-control refuses the display name itself: a '.' is its signal separator
    with pytest.raises(ValueError, match="not allowed"):
        control.ss(sys, name=model.display_name)
    # a name given is sanitised by the same rule as the default
    assert model.statespace(outputs=["q"], name=model.display_name).name == model.name
    assert us.longitudinal_model(CESSNA, "quasisteady", name="v1.2").name == "v1_2"


@pytest.mark.parametrize(("name", "expected"), [
    ("a.b", "a_b"), ("a$b", "a_b"), ("y[0:2]", "y_0_2_"), ("tab\tnew\nline", "tab_new_line"),
    (" . ", "_"), ("Ünïcode ✈", "Ünïcode ✈")])
def test_system_name_writes_each_reserved_character_as_an_underscore(name, expected):
    # expected by hand: '.', '$', '[', ']', ':' and whitespace other than ' ' -> '_', stripped
    assert system_name(name) == expected
    control.ss([[-1.0]], [[1.0]], [[1.0]], [[0.0]], name=expected)  # python-control accepts it


def test_the_system_name_carries_through_interconnect_feedback_and_c2d():
    model = us.LongitudinalModel(CESSNA, "unsteady")
    plant = model.statespace(outputs=["q"])
    # interconnect: connections by '<system>.<signal>' and states '<system>_<state>'
    closed = control.interconnect(
        [plant, _damper()], connections=[[f"{plant.name}.elevator", "damper.elevator"],
                                         ["damper.q", f"{plant.name}.q"]],
        inplist=["damper.command"], outlist=[f"{plant.name}.q"], inputs=["command"],
        outputs=["q"])
    assert closed.state_labels == [f"{plant.name}_{s}" for s in plant.state_labels]
    table = us.modes_table(closed, reference=model.quasisteady.statespace(outputs=["q"]),
                           airspeed=CESSNA.condition.airspeed, chord=CESSNA.airframe.wing_chord)
    # (it finds the rigid-body states by their suffix)
    assert "short period" in [m.name for m in table]
    # feedback names its result and signals generically (sys[k], y[0]) unless told:
    # the plant's names, given back, are names python-control accepts
    gain = control.ss([], [], [], [[GAIN]])
    assert control.feedback(plant, gain, sign=1).output_labels == ["y[0]"]
    loop = control.feedback(plant, gain, sign=1, name=plant.name, inputs=plant.input_labels,
                            outputs=plant.output_labels, states=plant.state_labels)
    assert (loop.name, loop.output_labels, loop.input_labels) == (plant.name, ["q"],
                                                                  ["elevator"])
    np.testing.assert_allclose(loop.A, closed.A, atol=1e-9)
    # c2d appends '$sampled': the name before the '$' is the system name (no '$' in it)
    sampled = control.c2d(plant, 0.01)
    assert sampled.name.split("$") == [plant.name, "sampled"]
    assert us.short_period_model(plant).name == f"{plant.name} short period"


def test_modes_table_of_an_unnamed_feedback_loop_says_how_to_name_its_states():
    # control.feedback names the loop's states x[0], x[1], ... unless told: modes_table
    # cannot find the rigid body by name, and says how to keep the plant's names.
    model = us.LongitudinalModel(CESSNA, "quasisteady")
    plant = model.statespace(outputs=["q"])
    gain = control.ss([], [], [], [[GAIN]])
    loop = control.feedback(plant, gain, sign=1)
    assert loop.state_labels == [f"x[{k}]" for k in range(plant.nstates)]
    with pytest.raises(ValueError, match=r"python-control's generic x\[i\]: pass the plant's "
                       r"names, control.feedback\(plant, k, \.\.\., states=plant.state_labels\)"
                       r", or close the loop with control.interconnect"):
        us.modes_table(loop, airspeed=CESSNA.condition.airspeed,
                       chord=CESSNA.airframe.wing_chord)
    # the recipe of the message (and of docs/python_control.md) works
    named = control.feedback(plant, gain, sign=1, states=plant.state_labels)
    table = us.modes_table(named, airspeed=CESSNA.condition.airspeed,
                           chord=CESSNA.airframe.wing_chord)
    assert "short period" in [m.name for m in table]
    # a model whose states have their own names that lack one is not told about x[i]
    renamed = control.ss(plant.A, plant.B, plant.C, plant.D, states=["a", "b", "c", "d"])
    with pytest.raises(ValueError, match="none for 'u'") as caught:
        us.modes_table(renamed, airspeed=CESSNA.condition.airspeed,
                       chord=CESSNA.airframe.wing_chord)
    assert "generic" not in str(caught.value)


def test_a_python_control_legend_shows_the_system_name():
    models = [us.LongitudinalModel(CESSNA, a) for a in ("unsteady", "quasisteady")]
    omega = np.geomspace(0.1, 10.0, 5)
    responses = [m.frequency_response("q", "elevator", omega) for m in models]
    assert [r.sysname for r in responses] == [m.name for m in models]
    cplt = control.bode_plot(responses)
    try:
        legends = [leg for leg in cplt.figure.legends] + [
            ax.get_legend() for ax in cplt.axes.flat if ax.get_legend() is not None]
        texts = [t.get_text() for leg in legends for t in leg.get_texts()]
        assert texts == [m.name for m in models]
    finally:
        plt.close(cplt.figure)
    # a channel indexed by python-control carries its suffix after a '$'
    sys = models[0].statespace(outputs=["q"])
    assert sys[0, 0].name.split("$") == [sys.name, "indexed"]
