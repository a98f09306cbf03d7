"""Arguments of the gust figures that were taken and answered with plausible wrong data."""

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

import unsteady_ss as us  # noqa: E402
from unsteady_ss.paper import gust_figures as gf  # noqa: E402
from unsteady_ss.paper import gust_plotting as gp  # noqa: E402


@pytest.fixture(scope="module")
def models():
    aircraft = us.navion()
    return {k: us.longitudinal_model(aircraft, k, gust=True) for k in ("unsteady", "quasisteady")}


@pytest.mark.parametrize("omega, message", [
    ([10.0, 1.0, 5.0], "strictly increasing"),  # was: another unwrapped phase, no error
    ([1.0, 1.0, 2.0], "strictly increasing"),
    ([-1.0, 1.0], r"omega must be > 0"),  # was: the response at -1 rad/s
    ([0.0, 1.0], r"omega must be > 0"),
    ([1.0, np.nan], "omega must be finite"),  # was: a nan magnitude
    ([], "omega must not be empty"),  # was: an empty figure
])
def test_gust_bode_and_turbulence_data_refuse_a_bad_frequency_grid(models, omega, message):
    with pytest.raises(ValueError, match=message):
        gf.gust_bode_data(models, omega)
    with pytest.raises(ValueError, match=message):
        gf.turbulence_figure_data(us.navion(), models, omega)


def test_gust_bode_phase_is_the_model_phase_on_an_increasing_grid(models):
    omega = np.array([0.5, 2.0, 8.0])
    data = gf.gust_bode_data(models, omega)
    # reference: python-control's own frequency response of the q / w_gust channel
    sys = models["unsteady"]
    h = np.asarray(sys(1j * omega))[sys.output_labels.index("q"), sys.input_labels.index("w_gust")]
    assert np.allclose(data.unsteady["q"].magnitude, np.abs(h), rtol=1e-12)
    wrapped = np.angle(np.exp(1j * np.radians(data.unsteady["q"].phase_deg)))
    assert np.allclose(wrapped, np.angle(h), atol=1e-12)


def test_gust_data_refuse_other_model_sets(models):
    aircraft = us.navion()
    extra = {**models, "other": models["unsteady"]}  # was: written beside the two
    with pytest.raises(ValueError, match=r"unknown keys \['other'\] in models; allowed are "
                                         "unsteady, quasisteady"):
        gf.gust_bode_data(extra, [1.0, 2.0])
    with pytest.raises(ValueError, match=r"missing keys \['quasisteady'\] in models"):
        gf.discrete_gust_data(aircraft, {"unsteady": models["unsteady"]}, None)
    still = {k: us.longitudinal_model(aircraft, k) for k in models}  # was: "'w_gust' is not in list"
    with pytest.raises(ValueError, match=r"models\['unsteady'\] must be a model with the input"):
        gf.gust_bode_data(still, [1.0, 2.0])
    with pytest.raises(TypeError, match="models must be a dict"):
        gf.gust_bode_data([models["unsteady"]], [1.0, 2.0])


def test_kussner_figure_data_and_turbulence_plot_name_their_bad_arguments(models):
    with pytest.raises(ValueError, match="s_max must be"):
        gf.kussner_figure_data(s_max=-5.0)
    with pytest.raises(TypeError, match="samples must be an integer"):
        gf.kussner_figure_data(samples=801.5)
    # 20 samples over 1e4 half-chords: one every 526, too coarse for any rate of the fits
    with pytest.raises(RuntimeError, match=r"^the 1-term Küssner fit failed: .*do not resolve"):
        gf.kussner_figure_data(s_max=1e4, samples=20)
    data = gf.turbulence_figure_data(us.navion(), models, [1.0, 2.0])
    with pytest.raises(ValueError, match="output must be one of 'q', 'n_z'; got 'alpha'"):
        gp.plot_turbulence(data, output="alpha")  # was: KeyError 'alpha'
    plt.close("all")


def test_gust_plots_refuse_another_record_and_the_wrong_number_of_axes(models):
    bode = gf.gust_bode_data(models, [1.0, 2.0])
    with pytest.raises(TypeError, match="data must be a KussnerFigureData .*got GustBodeData"):
        gp.plot_kussner(bode)  # was: AttributeError 's'
    with pytest.raises(TypeError, match="data must be a TurbulenceFigureData"):
        gp.plot_turbulence(bode)
    fig, axes = plt.subplots(1, 3)
    with pytest.raises(ValueError, match="ax must hold 2 x 2 Axes; got 3"):
        gp.plot_gust_bode(bode, ax=axes)  # was: numpy's "cannot reshape array of size 3"
    with pytest.raises(TypeError, match="ax must be matplotlib Axes; got str"):
        gp.plot_gust_bode(bode, ax=["a", "b", "c", "d"])
    plt.close("all")
