"""The packaged NREL Phase VI data: loaders, cross-checks between sources, errors."""
import pathlib

import numpy as np
import pandas as pd
import pytest

import wecode
from wecode.hawt import phase_vi


def test_facts():
    f = wecode.hawt.nrel_phase_vi_facts()
    assert f["blades"] == 2
    assert f["hub_radius_m"] == 0.432 and f["tip_radius_m"] == 5.029
    assert f["rotor_speed_rpm"] == 71.9
    # the 3 deg tip pitch of the test is FAST's blade pitch plus its tip twist
    assert f["blade_pitch_deg"] + f["tip_twist_deg"] == pytest.approx(f["tip_pitch_deg"])
    assert f["tip_pitch_deg"] == pytest.approx(3.0)


def test_blade_table_spans_the_blade():
    b = wecode.hawt.nrel_phase_vi_blade()
    f = wecode.hawt.nrel_phase_vi_facts()
    assert len(b) == 21
    assert np.all(np.diff(b["r_m"]) > 0)
    # the element spans tile the blade from hub to tip (PROVENANCE: 4.5976 vs 4.597 m)
    assert b["dr_m"].sum() == pytest.approx(f["tip_radius_m"] - f["hub_radius_m"], abs=1e-3)
    edges = f["hub_radius_m"] + np.concatenate([[0.0], np.cumsum(b["dr_m"])])
    centres = 0.5 * (edges[:-1] + edges[1:])
    np.testing.assert_allclose(b["r_m"], centres, atol=2e-3)
    # pitch_deg = 0 is the test: section pitch at the outer element ~3.1 deg, tip node 3.0 deg
    assert b["section_pitch_deg"].iloc[-1] == pytest.approx(3.104, abs=1e-3)


def test_fast_geometry_agrees_with_report_table_a1():
    fast = wecode.hawt.nrel_phase_vi_blade("fast")
    rep = wecode.hawt.nrel_phase_vi_blade("report")
    s809 = fast[fast["polar_csv"] != "cylinder_root.csv"]
    s809 = s809[s809["r_m"] > 1.3]  # the transition element is an average over its span
    chord = np.interp(s809["r_m"], rep["r_m"], rep["chord_m"])
    twist = np.interp(s809["r_m"], rep["r_m"], rep["twist_deg"])
    np.testing.assert_allclose(s809["chord_m"], chord, atol=3e-3)
    np.testing.assert_allclose(s809["twist_deg"], twist, atol=0.2)


def test_polars_load_and_are_increasing():
    for name in ("outboard", "800", "600", "410", "354", "298", "242", "185", "129",
                 "cylinder", "osu", "osu-viterna"):
        t = wecode.hawt.nrel_phase_vi_polar(name)
        assert {"alpha_deg", "cl", "cd"} <= set(t.columns)
        assert np.all(np.diff(t["alpha_deg"]) > 0), name
        assert np.all(t["cd"] > -1e-3), name
    full = wecode.hawt.nrel_phase_vi_polar("osu-viterna")
    assert full["alpha_deg"].iloc[0] == -180 and full["alpha_deg"].iloc[-1] == 180


def test_fast_outboard_and_800_tables_and_inboard_stall_delay():
    out = wecode.hawt.nrel_phase_vi_polar("outboard")
    t800 = wecode.hawt.nrel_phase_vi_polar("800")
    # the two share the negative and back sides but differ from 5 to 90 deg
    # (PROVENANCE.md calls them identical; the files are not)
    neg = out["alpha_deg"] <= 3.1
    pd.testing.assert_frame_equal(out[neg], t800[neg])
    assert np.interp(7.1, t800["alpha_deg"], t800["cl"]) > np.interp(7.1, out["alpha_deg"],
                                                                      out["cl"]) + 0.03
    t185 = wecode.hawt.nrel_phase_vi_polar("185")
    # stall delay: above ~10 deg the inboard table lifts far more than the outboard one
    a = 15.0
    assert np.interp(a, t185["alpha_deg"], t185["cl"]) > 1.3 * np.interp(a, out["alpha_deg"],
                                                                          out["cl"])


def test_osu_drag_choice():
    osu = wecode.hawt.nrel_phase_vi_polar("osu")
    raw = pd.read_csv(phase_vi.phase_vi_data_path("s809_osu_re750k_measured.csv"), comment="#")
    wake = raw["cdw"].notna()
    np.testing.assert_array_equal(osu.loc[wake, "cd"], raw.loc[wake, "cdw"])
    np.testing.assert_array_equal(osu.loc[~wake, "cd"], raw.loc[~wake, "cdp"])
    assert set(osu["cd_source"]) == {"wake rake", "pressure"}


def test_measured_torque():
    m = wecode.hawt.nrel_phase_vi_measured()
    assert list(m["sequence"]) == ["S", "H", "H", "H", "H", "H", "H"]
    assert m.loc[m["sequence"] == "S", "wind_speed_ms"].tolist() == [7.0]
    # torque x Omega reproduces the recorded rotor power (PROVENANCE: within 0.01 %)
    omega = m["rpm"] * np.pi / 30.0
    np.testing.assert_allclose(m["torque_Nm"] * omega / 1e3, m["rotor_power_kW"], rtol=2e-4)
    assert m["yaw_deg"].abs().max() <= 0.5


def test_unsteady_time_scales():
    b = wecode.hawt.nrel_phase_vi_blade()
    f = wecode.hawt.nrel_phase_vi_facts()
    tc, ti = wecode.hawt.unsteady_time_scales(b["r_m"], b["chord_m"], 71.9,
                                              radius=f["tip_radius_m"], wind_speed=[7.0, 25.0])
    # tip: c/(Omega r) ~ 0.01 s, the order the book quotes for the tip of a large turbine
    assert 0.005 < tc[-1] < 0.02
    # D/U ~ 1.4 s at 7 m/s, 0.4 s at 25 m/s
    np.testing.assert_allclose(ti * np.array([7.0, 25.0]), 2 * 5.029)
    omega = 71.9 * 2 * np.pi / 60
    # a chord travels one chord length in c/(Omega r): (time) * (speed) = chord
    np.testing.assert_allclose(tc * omega * b["r_m"], b["chord_m"])
    with pytest.raises(ValueError, match="wind_speed"):
        wecode.hawt.unsteady_time_scales(1.0, 0.5, 71.9, radius=5.0, wind_speed=0.0)
    with pytest.raises(ValueError, match="rotor_speed_rpm"):
        wecode.hawt.unsteady_time_scales(1.0, 0.5, -1.0, radius=5.0, wind_speed=5.0)
    with pytest.raises(ValueError, match="radius"):
        wecode.hawt.unsteady_time_scales(1.0, 0.5, 71.9, radius=0.0, wind_speed=5.0)
    # radius and wind speed by keyword only: a diameter by position is refused
    with pytest.raises(TypeError):
        wecode.hawt.unsteady_time_scales(b["r_m"], b["chord_m"], 71.9,
                                         2 * f["tip_radius_m"], [7.0, 25.0])


def test_missing_data_file_is_named():
    with pytest.raises(FileNotFoundError, match="no_such_table.csv"):
        phase_vi.phase_vi_data_path("no_such_table.csv")


def test_missing_packaged_file_is_named(monkeypatch, tmp_path):
    # the loaders report which packaged file is missing
    monkeypatch.setattr(phase_vi, "_DATA_DIR", ("data", "no_such_folder"))
    with pytest.raises(FileNotFoundError, match="measured_torque.csv"):
        wecode.hawt.nrel_phase_vi_measured()
    with pytest.raises(FileNotFoundError, match="blade.csv"):
        wecode.hawt.nrel_phase_vi_blade()


def test_polar_file_with_non_increasing_angles(tmp_path):
    p = tmp_path / "bad_polar.csv"
    p.write_text("# a table\nalpha_deg,cl,cd\n0,0.1,0.01\n5,0.6,0.01\n4,0.5,0.02\n")
    with pytest.raises(ValueError, match="bad_polar.csv.*increasing"):
        wecode.hawt.read_polar_csv(p)
    q = tmp_path / "nan_polar.csv"
    q.write_text("alpha_deg,cl,cd\n0,0.1,0.01\n5,,0.01\n")
    with pytest.raises(ValueError, match="nan_polar.csv"):
        wecode.hawt.read_polar_csv(q)
    with pytest.raises(FileNotFoundError, match="nowhere.csv"):
        wecode.hawt.read_polar_csv(pathlib.Path(tmp_path / "nowhere.csv"))


def test_bad_names():
    with pytest.raises(ValueError, match="polar"):
        wecode.hawt.nrel_phase_vi_polar("naca0012")
    with pytest.raises(ValueError, match="table"):
        wecode.hawt.nrel_phase_vi_blade("other")
    with pytest.raises(ValueError, match="polars"):
        wecode.hawt.nrel_phase_vi_airfoils("bogus")


def test_data_is_inside_the_package():
    p = phase_vi.phase_vi_data_path("PROVENANCE.md")
    assert pathlib.Path(wecode.__file__).parent in p.parents
    assert "Viterna" in p.read_text()
