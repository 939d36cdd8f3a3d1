"""Airfoil data: tables, the linear fit of Section 3.11 (3.137)-(3.138), design points."""
import re

import numpy as np
import pytest

import wecode


@pytest.mark.equation("3.137")
def test_linear_lift_slope_and_intercept_by_finite_differences():
    # The WF-1 fit of Sec. 3.11: C_l = 0.368 + 0.0942 alpha (alpha in degrees).
    foil = wecode.hawt.naca4415_wf1_airfoil()
    alpha = np.linspace(-4.0, 14.0, 37)
    cl = wecode.airfoils.linear_lift_coefficient(alpha, foil.cl0, foil.cl_alpha_per_deg)
    np.testing.assert_allclose(np.diff(cl) / np.diff(alpha), 0.0942, rtol=1e-12)
    assert wecode.airfoils.linear_lift_coefficient(0.0, 0.368, 0.0942) == pytest.approx(0.368)
    # zero lift angle: C_l changes sign there
    a0 = foil.zero_lift_alpha_deg
    assert foil.cl(a0 - 1e-6) < 0 < foil.cl(a0 + 1e-6)
    np.testing.assert_allclose(foil.cl(alpha), cl)


@pytest.mark.equation("3.138")
def test_quadratic_drag_by_second_differences():
    foil = wecode.hawt.naca4415_wf1_airfoil()
    h = 0.5
    alpha = np.arange(-4.0, 14.0 + h, h)
    cd = wecode.airfoils.quadratic_drag_coefficient(alpha, foil.cd0, foil.cd_alpha1, foil.cd_alpha2)
    # second difference / h^2 = 2 C_d,alpha2; first derivative at 0 = C_d,alpha1
    np.testing.assert_allclose(np.diff(cd, 2) / h**2, 2 * 0.0001055, rtol=1e-9)
    i0 = np.flatnonzero(alpha == 0.0)[0]
    assert (cd[i0 + 1] - cd[i0 - 1]) / (2 * h) == pytest.approx(0.000259, rel=1e-9)
    assert cd[i0] == pytest.approx(0.00994)


def test_linear_airfoil_design_point_is_the_maximum_lift_to_drag():
    foil = wecode.hawt.naca4415_wf1_airfoil()
    dp = foil.design_point()
    alpha = np.linspace(-2, 20, 220001)
    ratio = foil.cl(alpha) / foil.cd(alpha)
    assert dp.alpha_deg == pytest.approx(alpha[ratio.argmax()], abs=1e-3)
    assert foil.max_lift_to_drag() == pytest.approx(ratio.max(), rel=1e-9)


def test_table_interpolation_and_design_point():
    foil = wecode.Airfoil([-10, 0, 5, 10, 20], [-0.8, 0.2, 0.7, 1.1, 0.6],
                          [0.05, 0.01, 0.012, 0.02, 0.2])
    np.testing.assert_allclose(foil.cl([2.5, 7.5]), [0.45, 0.9])
    np.testing.assert_allclose(foil.cd(15.0), 0.11)
    dp = foil.design_point()
    # between table points the ratio is monotonic; check against a dense evaluation
    alpha = np.linspace(-5, 20, 25001)
    r = foil.cl(alpha) / foil.cd(alpha)
    assert dp.alpha_deg == pytest.approx(alpha[r.argmax()], abs=1e-3)
    assert dp.lift_to_drag == pytest.approx(r.max())


def test_s809_table_is_packaged_with_provenance():
    foil = wecode.hawt.s809_airfoil()
    assert foil.alpha_deg[0] == -180 and foil.alpha_deg[-1] == 180
    dp = foil.design_point()
    assert 5 < dp.alpha_deg < 10 and 40 < dp.lift_to_drag < 80
    import pathlib
    data = pathlib.Path(wecode.__file__).parent / "data"
    prov = data / "nrel_phase_vi" / "PROVENANCE.md"
    assert "0badc8d0f429a02c671c3a97905703c88c528e28" in prov.read_text()
    assert "wecode.hawt.s809_airfoil()" in prov.read_text()
    # one packaged copy: the Section 3.10 airfoil is the Phase VI outboard table
    assert not (data / "airfoils").exists()
    outboard = wecode.hawt.nrel_phase_vi_polar("outboard")
    np.testing.assert_array_equal(foil.alpha_deg, outboard["alpha_deg"])
    np.testing.assert_array_equal(foil.cl(foil.alpha_deg), outboard["cl"])
    np.testing.assert_array_equal(foil.cd(foil.alpha_deg), outboard["cd"])


@pytest.mark.parametrize("kwargs, name", [
    (dict(alpha_deg=[0, 0, 1], cl=[0, 1, 2], cd=[0.01] * 3), "alpha_deg"),
    (dict(alpha_deg=[0, 2, 1], cl=[0, 1, 2], cd=[0.01] * 3), "alpha_deg"),
    (dict(alpha_deg=[0, 1, 2], cl=[0, np.nan, 2], cd=[0.01] * 3), "cl"),
    (dict(alpha_deg=[0, 1, 2], cl=[0, 1, 2], cd=[0.01, -0.01, 0.01]), "cd"),
    (dict(alpha_deg=[0, 1, 2], cl=[0, 1], cd=[0.01] * 3), "same length"),
])
def test_bad_airfoil_tables(kwargs, name):
    with pytest.raises(ValueError, match=name):
        wecode.Airfoil(**kwargs)


def test_bad_linear_airfoil():
    with pytest.raises(ValueError, match="cl_alpha_per_deg"):
        wecode.LinearAirfoil(0.3, 0.0, 0.01)
    with pytest.raises(ValueError, match="cd0"):
        wecode.LinearAirfoil(0.3, 0.1, np.nan)


def test_one_table_check_for_every_polar_entry_point(tmp_path):
    # Airfoil, the Viterna extension and the CSV reader all reject a table whose angles go
    # back, with the same message (the CSV reader adds the file name).
    bad = dict(alpha_deg=[0.0, 5.0, 4.0], cl=[0.1, 0.6, 0.5], cd=[0.01, 0.01, 0.02])
    with pytest.raises(ValueError) as err:
        wecode.airfoils.check_polar(**bad)
    message = str(err.value)
    assert "alpha_deg" in message and "increasing" in message
    with pytest.raises(ValueError, match=re.escape(message)):
        wecode.Airfoil(**bad)
    with pytest.raises(ValueError, match=re.escape(message)):
        wecode.hawt.extend_polar_viterna(**bad, aspect_ratio=11.0)
    p = tmp_path / "back.csv"
    p.write_text("alpha_deg,cl,cd\n0,0.1,0.01\n5,0.6,0.01\n4,0.5,0.02\n")
    with pytest.raises(ValueError) as err:
        wecode.hawt.read_polar_csv(p)
    assert str(err.value) == f"airfoil table back.csv: {message}"
