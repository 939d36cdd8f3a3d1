"""Section 3.13.5: the NREL Phase VI rotor of the NASA Ames wind-tunnel tests, as data.

The Unsteady Aerodynamics Experiment (UAE) Phase VI rotor of NREL (2 blades, 10.06 m
diameter, S809 airfoil, 71.9 rpm, 3° tip pitch) was run in the NASA Ames 24.4 m × 36.6 m
wind tunnel in 2000; its measurements were the basis of the blind comparison of Simms et al.
(2001) shown in the book's Figure 3.35.  This module loads what wecode packages about it
(``wecode/data/nrel_phase_vi``, see its ``PROVENANCE.md``):

* the blade: the 21-element table of the FAST model (certification test 10), and the
  26 stations of the report's Table A-1 as a cross-check;
* the rotor facts (``rotor.toml``);
* the airfoil tables: FAST's outboard S809 table (OSU data extended with Viterna), FAST's
  inboard tables raised for stall delay, the root cylinder, and the measured OSU S809 table;
* the measured mean low-speed shaft torque (one Sequence S point, six Sequence H points).

:func:`nrel_phase_vi` builds the :class:`wecode.hawt.Rotor` with one of several airfoil
treatments (:data:`POLAR_TREATMENTS`), and :func:`nrel_phase_vi_measured` returns the
measurements.

References
----------
Hand, M. M. et al. (2001) *Unsteady Aerodynamics Experiment Phase VI: Wind Tunnel Test
Configurations and Available Data Campaigns*, NREL/TP-500-29955.

Simms, D. A., Schreck, S., Hand, M., Fingersh, L. J. (2001) *NREL Unsteady Aerodynamics
Experiment in the NASA-Ames Wind Tunnel: A Comparison of Predictions to Measurements*,
NREL/TP-500-29494.

Jonkman, J. M. et al., FAST certification test 10 (``CertTest/UAE_VI``), github.com/old-NWTC/FAST,
commit 0badc8d0f429a02c671c3a97905703c88c528e28.
"""
from __future__ import annotations

import functools
import pathlib


import numpy as np
from .._lazy import pandas as pd

from .._validation import check_positive
from ..airfoils import Airfoil, check_airfoil, check_polar
from .viterna import extend_polar_viterna

__all__ = ["POLAR_TREATMENTS", "phase_vi_data_path", "read_polar_csv", "nrel_phase_vi_facts",
           "nrel_phase_vi_blade", "nrel_phase_vi_polar", "nrel_phase_vi_airfoil", "s809_airfoil",
           "nrel_phase_vi_airfoils",
           "nrel_phase_vi", "nrel_phase_vi_measured", "unsteady_time_scales",
           "PHASE_VI_MODELS", "BOOK_SPREAD_7MS_PERCENT", "phase_vi_predictions",
           "phase_vi_comparison"]

_DATA_DIR = ("data", "nrel_phase_vi")

#: The airfoil treatments :func:`nrel_phase_vi` offers, with what each one is.
POLAR_TREATMENTS = {
    "fast": "FAST's element-wise tables: root cylinder, the inboard S809 tables raised for "
            "stall delay (Mod_S809_185 ... _600, r < 3.9 m), then Mod_S809_800 and the "
            "outboard table (OSU data extended with Viterna)",
    "fast-outboard": "FAST's outboard S809 table on every S809 element (no stall delay), root "
                     "cylinder",
    "osu-viterna": "the measured OSU S809 table (Re 0.75 million; wake-rake drag where "
                   "measured, pressure drag elsewhere) extended with Viterna-Corrigan (AR = 11, "
                   "matched at the last measured angle, 26.2°) on every S809 element, root "
                   "cylinder",
}

_AIRFOIL_NAMES = {"cylinder": "root cylinder (FAST cylinder.dat)",
                  "outboard": "S809, FAST Mod_S809_Outboard (OSU + Viterna)",
                  "osu-viterna": "S809, OSU measured + Viterna (AR 11)"}
_AIRFOIL_NAMES.update({n: f"S809, FAST Mod_S809_{n} (stall delay at r/R 0.{n})"
                       for n in ("129", "185", "242", "298", "354", "410", "600")})
_AIRFOIL_NAMES["800"] = "S809, FAST Mod_S809_800 (OSU + Viterna)"

#: Aspect ratio FAST's outboard table states it used for the Viterna extension.
PHASE_VI_VITERNA_ASPECT_RATIO = 11.0


def phase_vi_data_path(name: str) -> pathlib.Path:
    """Path of the packaged Phase VI data file ``name`` (e.g. ``"blade.csv"``).

    Raises
    ------
    FileNotFoundError
        If the file is not in the installed package, naming it.
    """
    import importlib.resources   # here, not at import: it brings tempfile and random

    base = importlib.resources.files("wecode").joinpath(*_DATA_DIR)
    path = pathlib.Path(str(base.joinpath(name)))
    if not path.is_file():
        raise FileNotFoundError(
            f"NREL Phase VI data file {name!r} not found in the wecode package (looked for "
            f"{path}); the package data folder wecode/data/nrel_phase_vi is incomplete")
    return path


def _read_csv(path: pathlib.Path) -> pd.DataFrame:
    return pd.read_csv(path, comment="#", skipinitialspace=True)


def read_polar_csv(path) -> pd.DataFrame:
    """Read an airfoil table (``alpha_deg, cl, cd[, cm]``; ``#`` comment lines) and check it.

    Parameters
    ----------
    path : str or pathlib.Path
        A CSV file, or the name of a packaged Phase VI table such as ``"s809_outboard.csv"``.

    Returns
    -------
    pandas.DataFrame
        The table, with float columns.

    Raises
    ------
    FileNotFoundError
        The file does not exist (named).
    ValueError
        Missing columns, non-numeric or NaN values, or angles that are not strictly
        increasing; the message names the file.
    """
    p = pathlib.Path(path)
    if not p.is_file():
        p = phase_vi_data_path(str(path)) if p.parent == pathlib.Path(".") else p
    if not p.is_file():
        raise FileNotFoundError(f"airfoil table {str(path)!r} not found")
    frame = _read_csv(p)
    missing = {"alpha_deg", "cl", "cd"} - set(frame.columns)
    if missing:
        raise ValueError(f"airfoil table {p.name}: missing column(s) {sorted(missing)}")
    cols = [c for c in ("alpha_deg", "cl", "cd", "cm") if c in frame.columns]
    try:
        frame = frame[cols].astype(float)
    except ValueError:
        raise ValueError(f"airfoil table {p.name}: non-numeric values") from None
    if frame.isna().any().any():
        raise ValueError(f"airfoil table {p.name}: empty or NaN values")
    return _checked_polar(frame, p.name)


def _checked_polar(frame: pd.DataFrame, name: str) -> pd.DataFrame:
    """``frame`` if its columns pass :func:`wecode.airfoils.check_polar`; else a ValueError naming the file."""
    try:
        check_polar(frame["alpha_deg"], frame["cl"], frame["cd"])
    except ValueError as err:
        raise ValueError(f"airfoil table {name}: {err}") from None
    return frame


@functools.lru_cache(maxsize=1)
def _facts() -> dict:
    import tomllib

    with phase_vi_data_path("rotor.toml").open("rb") as f:
        return tomllib.load(f)


def nrel_phase_vi_facts() -> dict:
    """The rotor facts of ``rotor.toml`` (blades, hub and tip radius, rpm, pitch, air density...).

    Returns
    -------
    dict
        Keys as in the file, e.g. ``blades`` (2), ``hub_radius_m`` (0.432), ``tip_radius_m``
        (5.029), ``rotor_speed_rpm`` (71.9), ``blade_pitch_deg`` (4.815, FAST convention),
        ``tip_pitch_deg`` (3.0), ``air_density_kg_m3`` (1.246, FAST's value).
    """
    return dict(_facts())


def nrel_phase_vi_blade(table: str = "fast") -> pd.DataFrame:
    """The Phase VI blade geometry.

    Parameters
    ----------
    table : {"fast", "report"}
        ``"fast"``: the 21 AeroDyn v14 elements of FAST certification test 10 (element-centre
        radius, chord, twist, element span ``dr_m``, airfoil table), with ``section_pitch_deg``
        = FAST twist + blade pitch 4.815°, the pitch of each chord to the rotor plane in the
        test (3.1° at the outermost element centre, 3.0° at the tip).
        ``"report"``: the 26 stations of NREL/TP-500-29955 Table A-1 (report twist
        convention, tip −1.815°), a cross-check of the FAST table.

    Returns
    -------
    pandas.DataFrame
    """
    if table == "fast":
        frame = _read_csv(phase_vi_data_path("blade.csv"))
        frame["section_pitch_deg"] = frame["twist_deg"] + _facts()["blade_pitch_deg"]
        return frame
    if table == "report":
        return _read_csv(phase_vi_data_path("blade_tp500-29955_tableA1.csv"))
    raise ValueError(f"table must be 'fast' or 'report', got {table!r}")


def _osu_measured() -> pd.DataFrame:
    raw = _read_csv(phase_vi_data_path("s809_osu_re750k_measured.csv"))
    cd = raw["cdw"].where(raw["cdw"].notna(), raw["cdp"])
    frame = pd.DataFrame({"alpha_deg": raw["alpha_deg"], "cl": raw["cl"], "cd": cd,
                          "cm": raw["cm"],
                          "cd_source": np.where(raw["cdw"].notna(), "wake rake", "pressure")})
    return _checked_polar(frame, "s809_osu_re750k_measured.csv")


def nrel_phase_vi_polar(name: str) -> pd.DataFrame:
    """One S809 (or cylinder) table of the Phase VI model as a DataFrame.

    Parameters
    ----------
    name : str
        ``"outboard"``, ``"800"``, ``"600"``, ``"410"``, ``"354"``, ``"298"``, ``"242"``,
        ``"185"``, ``"129"`` (FAST's tables ``Mod_S809_<name>``; the number is r/R in
        thousandths where stall delay was applied), ``"cylinder"``, ``"osu"`` (the measured
        OSU table, −20.1° to 26.2°: ``cd`` is the wake-rake drag where measured and the
        pressure drag elsewhere, see ``cd_source``) or ``"osu-viterna"`` (that table extended
        to ±180° by :func:`wecode.hawt.extend_polar_viterna` with AR = 11).

    Returns
    -------
    pandas.DataFrame
        Columns ``alpha_deg``, ``cl``, ``cd`` (and ``cm``, ``cd_source`` or ``source`` where
        the table has them).
    """
    key = str(name).lower()
    if key == "osu":
        return _osu_measured()
    if key == "osu-viterna":
        osu = _osu_measured()
        return extend_polar_viterna(osu["alpha_deg"], osu["cl"], osu["cd"],
                                    PHASE_VI_VITERNA_ASPECT_RATIO)
    if key == "cylinder":
        return read_polar_csv(phase_vi_data_path("cylinder_root.csv"))
    files = {"outboard": "s809_outboard.csv"}
    files.update({n: f"s809_{n}.csv" for n in ("129", "185", "242", "298", "354", "410",
                                                "600", "800")})
    if key not in files:
        raise ValueError(f"unknown Phase VI polar {name!r}; choose from "
                         f"{sorted(files) + ['cylinder', 'osu', 'osu-viterna']}")
    return read_polar_csv(phase_vi_data_path(files[key]))


def nrel_phase_vi_airfoil(name: str):
    """One table of :func:`nrel_phase_vi_polar` as a :class:`wecode.Airfoil`.

    Parameters
    ----------
    name : str
        As for :func:`nrel_phase_vi_polar` (``"outboard"``, ``"800"`` ... ``"129"``,
        ``"cylinder"``, ``"osu"``, ``"osu-viterna"``).

    Returns
    -------
    wecode.Airfoil
        Linear interpolation of the table, end values held outside it.
    """
    table = nrel_phase_vi_polar(name)
    key = str(name).lower()
    return Airfoil(table["alpha_deg"].to_numpy(), table["cl"].to_numpy(),
                   table["cd"].to_numpy(), name=_AIRFOIL_NAMES.get(key, key))


def s809_airfoil() -> Airfoil:
    """S809 table of the FAST/AeroDyn model of the NREL Phase VI rotor (−180° to 180°).

    OSU measurements at Re = 0.75e6 (NREL/TP-442-7817 Appendix B) extended beyond stall by the
    Viterna method, as distributed with FAST (CertTest/UAE_VI, ``Mod_S809_Outboard.dat``).  It is
    the Phase VI outboard table, ``wecode.hawt.nrel_phase_vi_airfoil("outboard")``, read from
    ``wecode/data/nrel_phase_vi/s809_outboard.csv`` (provenance in that folder's
    ``PROVENANCE.md``).  A model input, not a measurement.
    """
    return nrel_phase_vi_airfoil("outboard")


def nrel_phase_vi_airfoils(polars: str = "fast") -> list:
    """One :class:`wecode.Airfoil` per blade element of :func:`nrel_phase_vi_blade`.

    Parameters
    ----------
    polars : str or airfoil
        One of :data:`POLAR_TREATMENTS`, or an airfoil object (``cl(alpha_deg)``,
        ``cd(alpha_deg)``, e.g. a :class:`wecode.Airfoil`) to use on every S809 element.

    Returns
    -------
    list of wecode.Airfoil
        21 airfoils (the same object for elements that share a table).
    """
    custom = not isinstance(polars, str)
    if custom:
        check_airfoil(polars, "polars (not one of the POLAR_TREATMENTS names)")
    if not custom and polars not in POLAR_TREATMENTS:
        raise ValueError(f"polars must be one of {sorted(POLAR_TREATMENTS)}, got {polars!r}")
    blade = nrel_phase_vi_blade("fast")
    cache = {}

    def make(key):
        if key not in cache:
            cache[key] = nrel_phase_vi_airfoil(key)
        return cache[key]

    out = []
    for csv in blade["polar_csv"]:
        if csv == "cylinder_root.csv":
            key = "cylinder"
        elif custom:
            out.append(polars)
            continue
        elif polars == "fast":
            key = csv.removeprefix("s809_").removesuffix(".csv")
        elif polars == "fast-outboard":
            key = "outboard"
        else:
            key = "osu-viterna"
        out.append(make(key))
    return out


def nrel_phase_vi(polars: str = "fast"):
    """The NREL Phase VI rotor as a :class:`wecode.hawt.Rotor`, as tested at NASA Ames (upwind).

    Two blades, tip radius 5.029 m, hub radius 0.432 m, the 21 elements of the FAST model
    (:func:`nrel_phase_vi_blade`, with FAST's element spans ``dr_m`` as the widths of the
    sums) with ``twist_deg`` the section pitch of the test, so that ``pitch_deg=0`` is the
    tested condition (3° at the tip chord).

    Parameters
    ----------
    polars : str or airfoil, default ``"fast"``
        The airfoil treatment, one of :data:`POLAR_TREATMENTS`, or an airfoil object used on
        every S809 element (the root cylinder stays).

    Returns
    -------
    wecode.hawt.Rotor
        Use ``rotor.operating_point(wind_speed, 71.9)`` for the torque [N·m], power and thrust.
    """
    facts = _facts()
    blade = nrel_phase_vi_blade("fast")
    from .bem import Rotor
    return Rotor(radius=facts["tip_radius_m"], blades=facts["blades"],
                         r=blade["r_m"].to_numpy(), chord=blade["chord_m"].to_numpy(),
                         twist_deg=blade["section_pitch_deg"].to_numpy(),
                         airfoil=nrel_phase_vi_airfoils(polars),
                         hub_radius=facts["hub_radius_m"], dr=blade["dr_m"].to_numpy())


def nrel_phase_vi_measured() -> pd.DataFrame:
    """Measured mean low-speed shaft torque of the Phase VI rotor, upwind, zero yaw.

    Record means from the NREL WDH workbook (channel LSSTQCOR), one Sequence S point (7 m/s)
    and six Sequence H points (7-25 m/s); nominal wind speeds, no standard deviations.

    Returns
    -------
    pandas.DataFrame
        Columns ``wind_speed_ms``, ``torque_Nm``, ``sequence`` (``"S"`` or ``"H"``),
        ``record``, ``yaw_deg``, ``rpm``, ``rotor_power_kW``, ``thrust_N``, ``rho_kg_m3``.
    """
    frame = _read_csv(phase_vi_data_path("measured_torque.csv"))
    frame["sequence"] = frame["sequence"].astype(str).str.strip()
    return frame


def unsteady_time_scales(r, chord, rotor_speed_rpm, *, radius, wind_speed):
    """The two time scales of Section 3.13.3: chord transit c/(Ωr) and inflow D/U.

    ``unsteady_time_scales(r, chord, rotor_speed_rpm, radius=..., wind_speed=...)``: the
    package gives a rotor's size by its radius.

    Parameters
    ----------
    r, chord : array_like
        Element radius [m] and chord [m], > 0.
    rotor_speed_rpm : float
        Rotor speed [rpm], > 0.
    radius : float
        Rotor radius R [m], > 0 (D = 2R).
    wind_speed : array_like
        Free-stream wind speed U [m/s], > 0.

    Returns
    -------
    chord_time, inflow_time : numpy.ndarray
        c/(Ωr) [s] per element (the dynamic-stall time scale; the relative wind at the
        element is close to Ωr) and D/U [s] per wind speed (the dynamic-inflow time scale).
    """
    r = check_positive("r", r)
    c = check_positive("chord", chord)
    omega = check_positive("rotor_speed_rpm", rotor_speed_rpm) * np.pi / 30.0
    d = 2.0 * check_positive("radius", radius)
    u = check_positive("wind_speed", wind_speed)
    return c / (omega * r), d / u


#: The modelling choices of Figure 3.35: key -> (label, polars, tip_loss, solver).  ``solver``
#: is ``"robust"`` (the production Method 2 solver of ``wecode.hawt.Rotor.solve``) or
#: ``"fixed-point"`` (the book's iteration of Method 2, the reference algorithm).
PHASE_VI_MODELS = {
    "fast": ("FAST element-wise tables (stall delay inboard)", "fast", True, "robust"),
    "fast-outboard": ("FAST outboard table everywhere", "fast-outboard", True, "robust"),
    "osu-viterna": ("OSU measured table + Viterna", "osu-viterna", True, "robust"),
    "fast-no-tip-loss": ("FAST element-wise tables, no tip loss", "fast", False, "robust"),
    "fast-fixed-point": ("FAST element-wise tables, book's fixed-point Method 2", "fast", True,
                         "fixed-point"),
}

#: The spread at 7 m/s that the textbook quotes (Section 3.13.5) for the low-speed shaft torque
#: predicted by the nine aeroelastic codes of its Figure 3.35 (a subset of the nineteen blind
#: predictions): 25 % to 175 % of the measured torque.
BOOK_SPREAD_7MS_PERCENT = (25.0, 175.0)


#: The book's fixed point as printed: the plain iteration (relaxation 1), without the restarts
#: of the default.
_SOLVER_METHODS = {"robust": dict(method="bracketed"),
                   "fixed-point": dict(method="fixed_point", relaxation=1.0)}


def phase_vi_predictions(wind_speed=None, rotor_speed_rpm=71.9, air_density=1.246,
                         models=None) -> pd.DataFrame:
    """Predicted low-speed shaft torque of the Phase VI rotor for each modelling choice.

    Parameters
    ----------
    wind_speed : array_like, optional
        Wind speeds U [m/s], > 0; default 5 to 25 m/s in steps of 0.5 m/s.
    rotor_speed_rpm : array_like, default 71.9
        Rotor speed [rpm] (broadcast against ``wind_speed``).
    air_density : array_like, default 1.246
        ρ [kg/m³] (FAST's value for the test; broadcast against ``wind_speed``).
    models : list of str, optional
        Keys of :data:`PHASE_VI_MODELS` (default all).

    Returns
    -------
    pandas.DataFrame
        Long format: ``model``, ``label``, ``wind_speed_ms``, ``rotor_speed_rpm``, ``tsr``,
        ``cp``, ``power_W``, ``torque_Nm``, ``converged``, ``unconverged_elements``.
    """
    u = np.arange(5.0, 25.01, 0.5) if wind_speed is None else wind_speed
    keys = list(PHASE_VI_MODELS) if models is None else list(models)
    frames = []
    rotors = {}
    for key in keys:
        if key not in PHASE_VI_MODELS:
            raise ValueError(f"unknown model {key!r}; choose from {sorted(PHASE_VI_MODELS)}")
        label, polars, tip_loss, solver = PHASE_VI_MODELS[key]
        rotor = rotors.setdefault(polars, nrel_phase_vi(polars))
        f = rotor.operating_point(u, rotor_speed_rpm, 0.0, air_density,
                                  tip_loss=tip_loss, **_SOLVER_METHODS[solver]).to_frame()
        f.insert(0, "label", label)
        f.insert(0, "model", key)
        frames.append(f)
    return pd.concat(frames, ignore_index=True)


def phase_vi_comparison(models=None) -> pd.DataFrame:
    """Each prediction as a percentage of the measured torque at every measured point.

    Every measured record (:func:`nrel_phase_vi_measured`) is predicted at its own wind
    speed, measured rotor speed and air density.

    Parameters
    ----------
    models : list of str, optional
        Keys of :data:`PHASE_VI_MODELS` (default all).

    Returns
    -------
    pandas.DataFrame
        One row per measured record (index: wind speed and sequence), the measured torque
        [N·m], and one column per model with 100 × predicted / measured [%].  Where an
        element of that prediction did not converge, the value is kept and the model's entry
        in ``frame.attrs["unconverged"]`` lists the records.
    """
    m = nrel_phase_vi_measured()
    pred = phase_vi_predictions(m["wind_speed_ms"].to_numpy(), m["rpm"].to_numpy(),
                                m["rho_kg_m3"].to_numpy(), models)
    out = pd.DataFrame({"wind speed (m/s)": m["wind_speed_ms"], "sequence": m["sequence"],
                        "measured (N·m)": m["torque_Nm"]})
    unconverged = {}
    for key, g in pred.groupby("model", sort=False):
        pct = 100.0 * g["torque_Nm"].to_numpy() / m["torque_Nm"].to_numpy()
        out[PHASE_VI_MODELS[key][0] + " (%)"] = pct
        bad = ~g["converged"].to_numpy()
        if bad.any():
            unconverged[key] = [f"{u:g} m/s {s}" for u, s in
                                zip(m["wind_speed_ms"][bad], m["sequence"][bad])]
    out = out.set_index(["wind speed (m/s)", "sequence"])
    out.attrs["unconverged"] = unconverged
    return out
