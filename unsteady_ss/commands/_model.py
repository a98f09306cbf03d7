"""``unsteady-ss model AIRCRAFT.toml --out DIR``: a user's aircraft, unsteady against quasi-steady.

For the aircraft of a file (:func:`~unsteady_ss.read_aircraft`) the
command writes, through the package's output folder (whole or not at
all, :func:`~unsteady_ss._output_folder.staged_output`):

* ``modes.csv``: the modes of the unsteady model and of its quasi-steady
  twin (:meth:`~unsteady_ss.LongitudinalModel.modes`), one row each
  (one row per complex pair, its upper-half-plane member);
* ``bode.csv`` and ``bode.png``: the frequency responses of ``q`` and
  ``n_z`` to the elevator (:meth:`~unsteady_ss.LongitudinalModel.frequency_response`),
  both models, up to the reduced frequency :data:`MAX_REDUCED_FREQUENCY`;
* ``gust_rms.csv``: the RMS of ``alpha``, ``q`` and ``n_z`` in moderate
  Dryden turbulence at the aircraft's altitude
  (:func:`~unsteady_ss.turbulence_scales`, :func:`~unsteady_ss.turbulence_rms`);
* ``model.json``: all of it, with the aircraft and the settings: the
  :class:`ModelReport` the command returns, in the package's plain JSON
  (``ModelReport.load`` reads it back).
"""

from __future__ import annotations

import csv
import io

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

from .._defaults import EI_BAND
from .._files import write_atomic
from .._record import Record
from .._validation import as_flag, as_readable_file
from ..aircraft import LongitudinalModel, Mode, read_aircraft, turbulence_rms, turbulence_scales
from .._output_folder import staged_output

__all__ = ["BodeChannel", "MAX_REDUCED_FREQUENCY", "MODEL_FILES", "ModelAircraft", "ModelBode",
           "ModelGustRMS", "ModelReport", "model_report"]

#: The files the ``model`` command writes (and replaces with ``--force``).
MODEL_FILES = ("bode.csv", "bode.png", "gust_rms.csv", "model.json", "modes.csv")
#: Highest reduced frequency ``k = omega c / (2 U)`` of the Bode plots: the
#: top of the band the unsteady model's lag states are fitted on
#: (``EI_BAND``, as the gust study's Bode figure, :func:`~unsteady_ss.paper.gust_figures.valid_band`).
MAX_REDUCED_FREQUENCY = EI_BAND[1]
#: Lowest frequency of the Bode plots [rad/s]: below any phugoid.
MIN_FREQUENCY = 0.01
#: Frequencies of the Bode plots (geometric).
FREQUENCY_POINTS = 300
#: The two models compared, in the files' order.
VARIANTS = ("unsteady", "quasisteady")
#: The channels of the Bode plots: output, its unit per rad of elevator.
BODE_CHANNELS = (("q", "(rad/s)/rad"), ("n_z", "g/rad"))
#: The outputs of the gust RMS table, with their units.
GUST_OUTPUTS = (("alpha", "rad"), ("q", "rad/s"), ("n_z", "g"))
#: Turbulence of the gust RMS table (MIL-F-8785C), and the altitude [m]
#: taken for an aircraft file whose condition gives a density, not an
#: altitude (5000 ft).
GUST_SEVERITY, GUST_SPECTRUM, GUST_ALTITUDE_DEFAULT = "moderate", "dryden", 1524.0
#: [m] The lowest altitude of the gust RMS table: 20 ft, the reference height of
#: MIL-F-8785C's low-altitude intensity (its scale length ``L_w = h`` vanishes at
#: the ground); an aircraft below it (a sea-level condition) is taken there.
GUST_ALTITUDE_MIN = 6.096


class ModelAircraft(Record):
    """The aircraft of a :class:`ModelReport`: its name, file and flight condition (SI).

    Attributes
    ----------
    name, file : str
        The aircraft's name and the file it was read from.
    airspeed_m_s, density_kg_m3, wing_chord_m : float
        Its flight condition and chord.
    altitude_m : float or None
        Its altitude, None for a condition given by a density.
    """

    name: str
    file: str
    airspeed_m_s: float
    density_kg_m3: float
    altitude_m: float | None
    wing_chord_m: float


class BodeChannel(Record):
    """One elevator channel of one model: magnitude and unwrapped phase at ``omega_rad_s``.

    Attributes
    ----------
    output, aerodynamics, unit : str
        The output (``"q"``, ``"n_z"``), the model (:data:`VARIANTS`) and
        the magnitude's unit per rad of elevator.
    magnitude : ndarray
        ``|H(j omega)|``.
    phase_deg : ndarray
        The phase [deg], unwrapped from the first model's at the lowest
        frequency (the models' phases start together).
    """

    output: str
    aerodynamics: str
    unit: str
    magnitude: np.ndarray
    phase_deg: np.ndarray


class ModelBode(Record):
    """The Bode data of a :class:`ModelReport`: every channel on one frequency grid.

    Attributes
    ----------
    omega_rad_s : ndarray
        The frequencies [rad/s], up to ``max_reduced_frequency`` 2U/c.
    max_reduced_frequency : float
        :data:`MAX_REDUCED_FREQUENCY`.
    channels : dict of str to BodeChannel
        By ``"<output>/elevator <aerodynamics>"``.
    """

    omega_rad_s: np.ndarray
    max_reduced_frequency: float
    channels: dict[str, BodeChannel]


class ModelGustRMS(Record):
    """The RMS responses of a :class:`ModelReport` in MIL-F-8785C turbulence.

    Attributes
    ----------
    severity, spectrum : str
        :data:`GUST_SEVERITY` and :data:`GUST_SPECTRUM`.
    altitude_m, sigma_m_s, length_scale_m : float
        Where the turbulence is taken, its intensity and scale length.
    units : dict of str to str
        The unit of each output of ``GUST_OUTPUTS`` (alpha, q, n_z).
    rms : dict of str to dict of str to float
        ``rms[aerodynamics][output]``; NaN (null in JSON) for an output
        without a finite RMS (a neutral mode the gust drives), which
        `notes` explains.
    notes : tuple of str
        Why the turbulence's altitude differs from the aircraft's, why an
        RMS is missing.
    """

    severity: str
    spectrum: str
    altitude_m: float
    sigma_m_s: float
    length_scale_m: float
    units: dict[str, str]
    rms: dict[str, dict[str, float]]
    notes: tuple[str, ...]


class ModelReport(Record):
    """What ``unsteady-ss model`` found for an aircraft file: ``model.json``.

    Attributes
    ----------
    aircraft : ModelAircraft
        The aircraft and its flight condition.
    modes : dict of str to tuple of Mode
        Each model's modes (:meth:`~unsteady_ss.LongitudinalModel.modes`),
        by :data:`VARIANTS`.
    bode : ModelBode
        The elevator responses of :data:`BODE_CHANNELS`.
    gust_rms : ModelGustRMS
        The RMS responses in turbulence.
    files : tuple of str
        :data:`MODEL_FILES`.

    See Also
    --------
    model_report : makes it and writes its files.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> from unsteady_ss.commands import ModelReport, model_report
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "model"
    >>> report = model_report("examples/my_aircraft.toml", out)
    >>> sp = next(m for m in report.modes["unsteady"] if m.name == "short period")
    >>> round(sp.damping_ratio, 3), round(report.gust_rms.rms["unsteady"]["n_z"], 3)
    (0.445, 0.168)
    >>> ModelReport.load(out / "model.json").bode == report.bode
    True

    ``model.json`` is written in the plain encoding of published documents:
    a non-finite number is null, so an integrator's infinite time constant
    reads back as NaN.
    """

    aircraft: ModelAircraft
    modes: dict[str, tuple[Mode, ...]]
    bode: ModelBode
    gust_rms: ModelGustRMS
    files: tuple[str, ...]


def model_report(aircraft_file, out, *, force=False):
    """Write the modes, Bode plots and gust RMS of an aircraft file's models into `out`.

    Parameters
    ----------
    aircraft_file : path-like
        A TOML aircraft file (:func:`~unsteady_ss.read_aircraft`).
    out : path-like
        The output folder: absent or empty, or (with `force`) a folder with
        an earlier output; written whole or not at all.
    force : bool
        Replace the files of :data:`MODEL_FILES` in a non-empty folder
        (other files are kept).

    Returns
    -------
    ModelReport
        What the files hold (``model.json`` is its JSON).

    Raises
    ------
    ValueError, TypeError
        For a file that cannot be read as an aircraft, or an `out` that
        cannot take the output; `out` is then left as it was.

    See Also
    --------
    ModelReport : what it returns.
    unsteady_ss.LongitudinalModel : the models compared.
    unsteady_ss.paper.reproduce.reproduce : the main job, written the same way.

    Examples
    --------
    >>> import json, pathlib, tempfile
    >>> from unsteady_ss.commands import model_report
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "model"
    >>> report = model_report("examples/my_aircraft.toml", out)
    >>> sorted(p.name for p in out.iterdir())
    ['bode.csv', 'bode.png', 'gust_rms.csv', 'model.json', 'modes.csv']
    >>> json.loads((out / "model.json").read_text())["aircraft"]["name"]
    'Generic four-seater'
    >>> report.aircraft.name
    'Generic four-seater'
    """
    path = as_readable_file(aircraft_file, "aircraft_file")
    force = as_flag(force, "force")
    aircraft = read_aircraft(path)
    matplotlib.use("Agg")
    with staged_output(out, force=force, owned=MODEL_FILES) as stage:
        models = {v: LongitudinalModel(aircraft, v) for v in VARIANTS}
        report = ModelReport(aircraft=_aircraft_summary(aircraft, path),
                             modes={v: tuple(models[v].modes()) for v in VARIANTS},
                             bode=_bode(models, aircraft), gust_rms=_gust(models, aircraft),
                             files=MODEL_FILES)
        _write_csv(stage / "modes.csv", ["aerodynamics", "mode", "real_1_s", "imag_rad_s",
                                         "natural_frequency_rad_s", "damping_ratio",
                                         "time_constant_s"],
                   [[v, *_mode_row(m)] for v in VARIANTS for m in report.modes[v]])
        _write_bode_csv(stage / "bode.csv", report.bode)
        _write_csv(stage / "gust_rms.csv", ["aerodynamics", "output", "unit", "rms"],
                   [[v, name, unit, _number(report.gust_rms.rms[v][name])] for v in VARIANTS
                    for name, unit in GUST_OUTPUTS])
        _plot_bode(stage / "bode.png", report.bode, aircraft.name)
        report.save(stage / "model.json")
    return report


def _aircraft_summary(aircraft, path):
    """The aircraft's name, file and flight condition (SI)."""
    cond = aircraft.condition
    return ModelAircraft(name=aircraft.name, file=str(path), airspeed_m_s=cond.airspeed,
                         density_kg_m3=cond.density, altitude_m=cond.altitude,
                         wing_chord_m=aircraft.airframe.wing_chord)


def _number(x):
    """A float for a CSV field: None (an empty field) for NaN and infinity."""
    x = float(x)
    return x if np.isfinite(x) else None


def _mode_row(mode):
    """One mode as a row of plain numbers: eigenvalue, frequency, damping, time constant."""
    lam = complex(mode.eigenvalue)
    return [mode.name, lam.real, lam.imag, _number(mode.natural_frequency),
            _number(mode.damping_ratio), _number(mode.time_constant)]


def _bode(models, aircraft):
    """Magnitude and phase [deg] of each channel; each phase unwrapped from the first
    model's at the lowest frequency, within +-180 deg (the models' phases start together)."""
    rate = 2.0 * aircraft.condition.airspeed / aircraft.airframe.wing_chord  # k = omega / rate
    omega = np.geomspace(MIN_FREQUENCY, MAX_REDUCED_FREQUENCY * rate, FREQUENCY_POINTS)
    channels = {}
    for output, unit in BODE_CHANNELS:
        first = None  # the first model's phase at the lowest frequency: the others start near it
        for v in VARIANTS:
            fr = models[v].frequency_response(output, "elevator", omega)
            h = np.asarray(fr.complex).reshape(-1)
            phase = np.unwrap(np.angle(h))
            first = np.angle(h[0]) if first is None else first  # in [-180, 180]
            phase -= 2.0 * np.pi * np.round((phase[0] - first) / (2.0 * np.pi))
            channels[f"{output}/elevator {v}"] = BodeChannel(
                output=output, aerodynamics=v, unit=unit, magnitude=np.abs(h),
                phase_deg=np.degrees(phase))
    return ModelBode(omega_rad_s=omega, max_reduced_frequency=MAX_REDUCED_FREQUENCY,
                     channels=channels)


def _gust(models, aircraft):
    """RMS of :data:`GUST_OUTPUTS` in the turbulence of the aircraft's altitude, per model.

    An output the gust drives into a mode that is not asymptotically stable
    (an integrator) has no finite RMS: None, with the reason in ``"notes"``.
    """
    given = aircraft.condition.altitude
    altitude = GUST_ALTITUDE_DEFAULT if given is None else max(given, GUST_ALTITUDE_MIN)
    scales = turbulence_scales(altitude, GUST_SEVERITY, GUST_SPECTRUM)
    rms, notes = {}, []
    if given is not None and given < GUST_ALTITUDE_MIN:
        notes.append(f"the aircraft's altitude {given:g} m is below the low-altitude model's "
                     f"{GUST_ALTITUDE_MIN:g} m (20 ft, where its intensity is given; its scale "
                     "length L_w = h vanishes at the ground): the turbulence is taken there")
    for v in VARIANTS:
        rms[v] = {}
        for name, _ in GUST_OUTPUTS:
            try:
                rms[v][name] = turbulence_rms(models[v], scales.sigma, scales.length_scale,
                                              outputs=[name], model=GUST_SPECTRUM).rms[name]
            except ValueError as exc:  # an integrator seen: infinite variance
                rms[v][name] = float("nan")
                notes.append(f"{v} {name}: {exc}")
    return ModelGustRMS(severity=GUST_SEVERITY, spectrum=GUST_SPECTRUM, altitude_m=altitude,
                        sigma_m_s=scales.sigma, length_scale_m=scales.length_scale,
                        units=dict(GUST_OUTPUTS), rms=rms, notes=tuple(notes))


def _write_csv(path, header, rows):
    """A CSV file of `header` and `rows` (None written as an empty field), whole."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(header)
    writer.writerows([["" if x is None else repr(x) if isinstance(x, float) else x
                       for x in row] for row in rows])
    write_atomic(path, buf.getvalue())


def _write_bode_csv(path, bode):
    """``omega_rad_s`` and each channel's magnitude and phase, one row per frequency."""
    header, columns = ["omega_rad_s"], [bode.omega_rad_s.tolist()]
    for key, ch in bode.channels.items():
        tag = key.replace("/", "_per_").replace(" ", "_")
        header += [f"{tag}_magnitude [{ch.unit}]", f"{tag}_phase [deg]"]
        columns += [ch.magnitude.tolist(), ch.phase_deg.tolist()]
    _write_csv(path, header, [list(row) for row in zip(*columns)])


def _plot_bode(path, bode, aircraft_name):
    """``bode.png``: magnitude and phase of each channel, unsteady against quasi-steady."""
    omega = bode.omega_rad_s
    fig, axes = plt.subplots(2, len(BODE_CHANNELS), figsize=(10, 6), sharex=True,
                             layout="constrained")
    styles = {"unsteady": {"color": "C0", "ls": "-"}, "quasisteady": {"color": "C1", "ls": "--"}}
    try:
        for j, (output, unit) in enumerate(BODE_CHANNELS):
            for v in VARIANTS:
                ch = bode.channels[f"{output}/elevator {v}"]
                axes[0, j].loglog(omega, ch.magnitude, label=v, **styles[v])
                axes[1, j].semilogx(omega, ch.phase_deg, label=v, **styles[v])
            axes[0, j].set_title(f"{output} / elevator")
            axes[0, j].set_ylabel(f"|{output}/elevator| [{unit}]")
            axes[1, j].set_ylabel("phase [deg]")
            axes[1, j].set_xlabel("frequency [rad/s]")
            axes[0, j].legend(fontsize="small")
        for ax in axes.flat:
            ax.grid(True, which="both", alpha=0.3)
        fig.suptitle(f"{aircraft_name}: elevator responses, unsteady against quasi-steady "
                     f"(to reduced frequency k = \u03c9c/2U = {bode.max_reduced_frequency:g})")
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=110)
        write_atomic(path, buf.getvalue(), mode="wb")
    finally:
        plt.close(fig)
