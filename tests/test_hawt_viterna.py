"""Viterna-Corrigan extrapolation: the model's defining properties, and FAST's Phase VI table.

FAST's outboard S809 table (``Mod_S809_Outboard.dat``) states "OSU data ... Viterna used aspect
ratio=11".  Its negative-angle and back-side rows (31 rows from -180 to -30 and from 100 to
180 deg) are an independent reference: they were computed by someone else from the measured
OSU table and are reproduced here from that table alone, to the table's rounding.
"""
import numpy as np
import pandas as pd
import pytest

import wecode
from wecode.hawt.viterna import (extend_polar_viterna, viterna_cd_max, viterna_coefficients,
                                 viterna_lift_drag)


def _osu():
    return wecode.hawt.nrel_phase_vi_polar("osu")


def test_cd_max_from_aspect_ratio():
    # Viterna & Corrigan (1982): C_d,max = 1.11 + 0.018 AR, capped at AR = 50 (2.01).
    assert viterna_cd_max(11.0) == pytest.approx(1.308)
    assert viterna_cd_max(50.0) == pytest.approx(2.01)
    assert viterna_cd_max(80.0) == pytest.approx(2.01)
    # the FAST table's drag at -90 deg is exactly this value for its stated AR = 11
    fast = wecode.hawt.nrel_phase_vi_polar("outboard").set_index("alpha_deg")
    assert fast.loc[-90.0, "cd"] == pytest.approx(viterna_cd_max(11.0), abs=5e-5)


@pytest.mark.parametrize("alpha_s, cl_s, cd_s", [(20.1, 0.66, 0.3186), (15.0, 1.1, 0.08),
                                                 (26.2, 0.88, 0.526)])
def test_formulas_pass_through_matching_point_and_flat_plate(alpha_s, cl_s, cd_s):
    cl, cd = viterna_lift_drag([alpha_s, 90.0], alpha_s, cl_s, cd_s, 1.308)
    assert cl[0] == pytest.approx(cl_s, abs=1e-12)
    assert cd[0] == pytest.approx(cd_s, abs=1e-12)
    assert cl[1] == pytest.approx(0.0, abs=1e-12)
    assert cd[1] == pytest.approx(1.308, abs=1e-12)
    k = viterna_coefficients(alpha_s, cl_s, cd_s, 1.308)
    assert k["A1"] == pytest.approx(k["B1"] / 2)


def test_flat_plate_limit():
    # With AR -> large and a matching point on the flat-plate curves (C_l = C_d,max sin a cos a,
    # C_d = C_d,max sin^2 a), B2 = A2 = 0 and the model is the flat plate everywhere.
    a_s = 30.0
    s, c = np.sin(np.radians(a_s)), np.cos(np.radians(a_s))
    k = viterna_coefficients(a_s, 2.0 * s * c, 2.0 * s * s, 2.0)
    assert k["A2"] == pytest.approx(0.0, abs=1e-14)
    assert k["B2"] == pytest.approx(0.0, abs=1e-14)
    alpha = np.linspace(31.0, 89.0, 7)
    cl, cd = viterna_lift_drag(alpha, a_s, 2.0 * s * c, 2.0 * s * s, 2.0)
    a = np.radians(alpha)
    np.testing.assert_allclose(cl, np.sin(2 * a), atol=1e-12)
    np.testing.assert_allclose(cd, 2.0 * np.sin(a) ** 2, atol=1e-12)


def test_extended_table_is_complete_and_keeps_measured_rows():
    osu = _osu()
    ext = extend_polar_viterna(osu["alpha_deg"], osu["cl"], osu["cd"], 11.0)
    a = ext["alpha_deg"].to_numpy()
    assert a[0] == -180.0 and a[-1] == 180.0
    assert np.all(np.diff(a) > 0)
    meas = ext[ext["source"] == "measured"]
    np.testing.assert_array_equal(meas["alpha_deg"].to_numpy(), osu["alpha_deg"].to_numpy())
    np.testing.assert_array_equal(meas["cl"].to_numpy(), osu["cl"].to_numpy())
    # cl vanishes at +-90 and +-180, drag is largest at +-90 (= C_d,max) and symmetric about it
    t = ext.set_index("alpha_deg")
    for x in (-180.0, -90.0, 90.0, 180.0):
        assert t.loc[x, "cl"] == pytest.approx(0.0, abs=1e-12)
    assert t.loc[90.0, "cd"] == pytest.approx(1.308)
    assert t.loc[-90.0, "cd"] == pytest.approx(1.308)
    for x in (10.0, 20.0, 40.0, 60.0):
        assert t.loc[90.0 + x, "cd"] == pytest.approx(t.loc[-90.0 + x, "cd"], abs=1e-12)
        assert t.loc[-90.0 - x, "cd"] == pytest.approx(t.loc[-90.0 + x, "cd"], abs=1e-12)
    # the back side lifts 0.7 times the front side, with the opposite sign
    assert t.loc[150.0, "cl"] == pytest.approx(-0.7 * t.loc[30.0, "cl"])


def test_reproduces_fast_outboard_table_from_osu_data():
    osu = _osu()
    fast = wecode.hawt.nrel_phase_vi_polar("outboard")
    ext = extend_polar_viterna(osu["alpha_deg"], osu["cl"], osu["cd"], aspect_ratio=11.0,
                               alpha_stall_deg=20.1)
    m = fast.merge(ext[ext["source"] == "viterna"], on="alpha_deg", suffixes=("_fast", ""))
    side = (m["alpha_deg"] <= -30.0) | (m["alpha_deg"] >= 100.0)
    assert side.sum() == 25
    # FAST's values carry 3-4 decimals: agreement to their rounding
    np.testing.assert_allclose(m.loc[side, "cl"], m.loc[side, "cl_fast"], atol=5e-4)
    np.testing.assert_allclose(m.loc[side, "cd"], m.loc[side, "cd_fast"], atol=1e-4)
    # at +30 deg FAST's drag is the Viterna value too; its lift there is not (changed)
    at30 = m.set_index("alpha_deg").loc[30.0]
    assert at30["cd"] == pytest.approx(at30["cd_fast"], abs=1e-4)
    assert abs(at30["cl"] - at30["cl_fast"]) > 0.05


def test_wrong_matching_point_does_not_reproduce_fast():
    # the check above can fail: matching at the last OSU angle (26.2 deg) misses FAST's table
    osu = _osu()
    fast = wecode.hawt.nrel_phase_vi_polar("outboard").set_index("alpha_deg")
    ext = extend_polar_viterna(osu["alpha_deg"], osu["cl"], osu["cd"], 11.0).set_index(
        "alpha_deg")
    angles = [-150.0, -120.0, -60.0, -30.0, 120.0, 150.0]
    assert np.max(np.abs(ext.loc[angles, "cl"] - fast.loc[angles, "cl"])) > 0.02
    assert np.max(np.abs(ext.loc[angles, "cd"] - fast.loc[angles, "cd"])) > 0.02


def test_reproduces_positive_side_drag_of_fast_800_table():
    # Mod_S809_800 (used at r/R 0.80-0.87) keeps the Viterna drag on the positive side from
    # 40 to 90 deg, which the outboard table changed
    osu = _osu()
    t800 = wecode.hawt.nrel_phase_vi_polar("800").set_index("alpha_deg")
    ext = extend_polar_viterna(osu["alpha_deg"], osu["cl"], osu["cd"], aspect_ratio=11.0,
                               alpha_stall_deg=20.1).set_index("alpha_deg")
    angles = [40.0, 50.0, 60.0, 70.0, 80.0, 90.0]
    np.testing.assert_allclose(ext.loc[angles, "cd"], t800.loc[angles, "cd"], atol=1e-4)


def test_cd_max_option_equals_aspect_ratio_option():
    osu = _osu()
    a = extend_polar_viterna(osu["alpha_deg"], osu["cl"], osu["cd"], 11.0)
    b = extend_polar_viterna(osu["alpha_deg"], osu["cl"], osu["cd"], cd_max=1.308)
    pd.testing.assert_frame_equal(a, b)


@pytest.mark.parametrize("kwargs, match", [
    (dict(alpha_deg=[0.0, 5.0, 5.0], cl=[0, 0.5, 0.6], cd=[0.01] * 3, aspect_ratio=11),
     "alpha_deg"),
    (dict(alpha_deg=[0.0, 10.0, 5.0], cl=[0, 0.5, 0.6], cd=[0.01] * 3, aspect_ratio=11),
     "alpha_deg"),
    (dict(alpha_deg=[0.0, 5.0], cl=[0, 0.5, 0.6], cd=[0.01] * 2, aspect_ratio=11), "length"),
    (dict(alpha_deg=[0.0, 15.0], cl=[0, 1.0], cd=[0.01, 0.1]), "aspect_ratio"),
    (dict(alpha_deg=[0.0, 15.0], cl=[0, 1.0], cd=[0.01, 0.1], aspect_ratio=11, cd_max=1.3),
     "aspect_ratio"),
    (dict(alpha_deg=[0.0, 15.0], cl=[0, 1.0], cd=[0.01, 0.1], aspect_ratio=-1),
     "aspect_ratio"),
    (dict(alpha_deg=[0.0, 15.0], cl=[0, 1.0], cd=[0.01, 0.1], aspect_ratio=11,
          alpha_stall_deg=20.0), "alpha_stall_deg"),
    (dict(alpha_deg=[-5.0, 0.0], cl=[-0.3, 0.0], cd=[0.01, 0.01], aspect_ratio=11),
     "alpha_stall_deg"),
    (dict(alpha_deg=[0.0, np.nan], cl=[0, 1.0], cd=[0.01, 0.1], aspect_ratio=11),
     "alpha_deg"),
])
def test_bad_input(kwargs, match):
    with pytest.raises(ValueError, match=match):
        extend_polar_viterna(**kwargs)


def test_formula_range_checked():
    with pytest.raises(ValueError, match="alpha_deg"):
        viterna_lift_drag(120.0, 20.0, 0.7, 0.3, 1.3)
    with pytest.raises(ValueError, match="alpha_stall_deg"):
        viterna_coefficients(95.0, 0.7, 0.3, 1.3)
