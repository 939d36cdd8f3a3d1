"""Section 4.3.2.2, Myklestad method: Eqs. (4.33a)-(4.38), checked independently.

References used as independent checks: the Euler solution (4.29)-(4.32) for the non-rotating
uniform beam; Wright et al. (1982) as tabulated by Bir (2009), Table 3a, for the rotating
uniform beam (wecode/data/beams/PROVENANCE.md); a finite-element model with centrifugal
stiffening (wecode.beams.fem); the sympy derivation of the sequence equations.
"""
import numpy as np
import pytest
import sympy as sp
from scipy import optimize

import wecode
from wecode.beams import myklestad as mk
from wecode.derivations import myklestad_sequence_derivation

def unit_beam(n):
    """Uniform beam with EI = ρ̃ = L = 1: frequencies come out non-dimensional."""
    return wecode.beams.uniform_beam_stations(1.0, 1.0, 1.0, n)


@pytest.fixture(scope="module")
def derivation():
    return myklestad_sequence_derivation()


# ----------------------------------------------------------------------------- (4.33)
@pytest.mark.equation("4.33a", "4.33b")
def test_tension_equals_continuous_tension_at_section_midpoints():
    # Each lumped mass carries exactly the mass of its section at the section's centre, so
    # Σ m_j x_j = ∫ ρ̃ r dr over the sections outboard: F_{i+1} is the exact continuous
    # tension Ω² ρ̃ (L² - r²)/2 at the midpoint r of section i, and F_n = Ω² ρ̃ L²/2 at the root.
    rho, L, omega = 40.0, 15.0, 3.0
    m, ei, ln = wecode.beams.uniform_beam_stations(1e6, rho, L, 30)
    x = wecode.beams.station_radii(ln)
    F = wecode.beams.centrifugal_tension(m, ln, omega)
    assert F[0] == 0.0
    mid = x[:-1] - ln / 2
    mid[-1] = 0.0                     # the last section runs from the last mass to the root
    np.testing.assert_allclose(F[1:], omega**2 * rho * (L**2 - mid**2) / 2, rtol=1e-12)
    # Hub radius: every station moves out by r0.
    F0 = wecode.beams.centrifugal_tension(m, ln, omega, hub_radius=2.0)
    assert F0[-1] == pytest.approx(omega**2 * rho * ((L + 2) ** 2 - 4.0) / 2, rel=1e-12)
    # Vectorised over rotor speeds: ∝ Ω².
    rows = wecode.beams.centrifugal_tension(m, ln, [1.0, 2.0])
    np.testing.assert_allclose(rows[1], 4 * rows[0])


# ----------------------------------------------------------------------------- (4.34)-(4.37)
@pytest.mark.equation("4.34", "4.35", "4.36", "4.37")
def test_sequence_derivation_matches_printed_forms(derivation):
    d = derivation
    # (4.35)-(4.37) as printed follow from the free body; (4.34) as printed has an extra
    # -F_{i+1} θ_i that the free body does not give (erratum).
    assert sp.simplify(d.moment - d.printed_moment) == 0
    assert sp.simplify(d.slope - d.printed_slope) == 0
    assert sp.simplify(d.deflection - d.printed_deflection) == 0
    s = d.symbols
    assert sp.simplify(d.printed_shear - d.shear + d.tension * s["theta_i"]) == 0
    # The implementation carries every station as the derivation says: apply the derived
    # expressions to the package's station i values and compare with its station i + 1.
    rng = np.random.default_rng(3)
    n = 6
    m, ei, ln = rng.uniform(1, 3, n), rng.uniform(50, 90, n), rng.uniform(0.5, 1.0, n)
    omega, speed = 2.7, 1.3
    seq = wecode.beams.myklestad_sequence(omega, m, ei, ln, speed, y1=0.8, theta1=-0.3)
    x = wecode.beams.station_radii(ln)
    args = [s[k] for k in ("y_i", "theta_i", "M_i", "S_i", "F_i", "m_i", "omega", "Omega",
                           "x_i", "l_i", "EI_i")]
    f = {k: sp.lambdify(args, getattr(d, k)) for k in
         ("tension", "shear", "moment", "slope", "deflection")}
    for i in range(n):
        vals = (seq.deflection[i], seq.slope[i], seq.moment[i], seq.shear[i], seq.tension[i],
                m[i], omega, speed, x[i], ln[i], ei[i])
        assert f["tension"](*vals) == pytest.approx(seq.tension[i + 1], rel=1e-12)
        assert f["shear"](*vals) == pytest.approx(seq.shear[i + 1], rel=1e-12)
        assert f["moment"](*vals) == pytest.approx(seq.moment[i + 1], rel=1e-11)
        assert f["slope"](*vals) == pytest.approx(seq.slope[i + 1], rel=1e-11)
        assert f["deflection"](*vals) == pytest.approx(seq.deflection[i + 1], rel=1e-11)


def _printed_shear_determinant(omega, co):
    """Δ(ω) with (4.34) as printed (extra -F_{i+1} θ_i); the rest as implemented."""
    lam = omega * omega
    ends = []
    for y, t in ((1.0, 0.0), (0.0, 1.0)):
        M = S = 0.0
        for i in range(co["a"].shape[1]):
            g = {k: co[k][0, i] for k in "macdlepq"}
            S = S - g["m"] * lam * y - co["tension"][0, i + 1] * t
            M = g["d"] * (M - g["a"] * S + g["c"] * t)
            y, t = y + g["l"] * t + g["p"] * M + g["q"] * S, t + g["e"] * M + g["p"] * S
        ends.append((y, t))
    return ends[0][0] * ends[1][1] - ends[1][0] * ends[0][1]


@pytest.mark.equation("4.34")
def test_printed_shear_form_fails_to_converge():
    # Uniform beam at non-dimensional rotor speed 6: Wright et al. give ω1 = 7.360.
    ref = wecode.beams.rotating_uniform_beam_reference()
    w1 = ref["frequencies"][6, 0]
    assert ref["rotor_speed"][6] == 6.0
    first = {}
    for n in (10, 20):
        co = wecode.beams.myklestad_transfer(*unit_beam(n), np.array([6.0])).coefficients
        grid = np.linspace(0.5, 40.0, 800)
        vals = np.array([_printed_shear_determinant(w, co) for w in grid])
        k = np.nonzero(np.diff(np.sign(vals)))[0]
        first[n] = (optimize.brentq(_printed_shear_determinant, grid[k[0]], grid[k[0] + 1],
                                    args=(co,)) if k.size else None)
    assert first[10] > 2 * w1            # far off with 10 stations ...
    assert first[20] is None             # ... and no root at all below 40 with 20
    # The corrected form converges to the published value.
    assert wecode.beams.myklestad_frequencies(*unit_beam(20), 6.0, 1)[0] == pytest.approx(w1, rel=0.02)


# ----------------------------------------------------------------------------- (4.38)
@pytest.mark.equation("4.38", "4.34", "4.35", "4.36", "4.37", "4.33a", "4.33b")
def test_residual_root_by_brentq_and_clamp_conditions():
    m, ei, ln = unit_beam(40)
    freqs = wecode.beams.myklestad_frequencies(m, ei, ln, 4.0, 3)
    # An independent scalar root finder on (4.38) itself, in brackets around each frequency
    # small enough to exclude its poles.
    for w in freqs:
        lo, hi = 0.999 * w, 1.001 * w
        assert np.sign(wecode.beams.myklestad_residual(lo, m, ei, ln, 4.0)) != np.sign(
            wecode.beams.myklestad_residual(hi, m, ei, ln, 4.0))
        root = optimize.brentq(wecode.beams.myklestad_residual, lo, hi, args=(m, ei, ln, 4.0),
                               xtol=1e-14, rtol=1e-14)
        assert root == pytest.approx(w, rel=1e-10)
    # The mode shapes satisfy the clamp: zero deflection and slope at the attachment.
    modes = wecode.beams.myklestad_modes(m, ei, ln, 4.0, 3)
    np.testing.assert_allclose(modes.frequencies, freqs, rtol=1e-14)
    assert np.all(np.abs(modes.deflection[:, -1]) < 1e-8)
    assert np.all(np.abs(modes.slope[:, -1]) < 1e-7)
    np.testing.assert_allclose(modes.deflection[:, 0], 1.0)
    # (4.38) from two explicit passes of the sequence at a frequency.
    p1 = wecode.beams.myklestad_sequence(freqs[0], m, ei, ln, 4.0, y1=1.0, theta1=0.0)
    p2 = wecode.beams.myklestad_sequence(freqs[0], m, ei, ln, 4.0, y1=0.0, theta1=1.0)
    yn = p1.deflection[-1] - p2.deflection[-1] * p1.slope[-1] / p2.slope[-1]
    assert abs(yn) < 1e-8 and abs(wecode.beams.myklestad_residual(freqs[0], m, ei, ln, 4.0)) < 1e-8


# ----------------------------------------------------------------------------- validation
@pytest.mark.equation("4.33a", "4.33b", "4.34", "4.35", "4.36", "4.37", "4.38")
def test_non_rotating_uniform_beam_against_euler():
    euler = wecode.beams.cantilever_frequencies(1.0, 1.0, 1.0, 3)
    errors = {}
    for n in (20, 40, 100):
        errors[n] = wecode.beams.myklestad_frequencies(*unit_beam(n), 0.0, 3) / euler - 1
    assert np.all(np.abs(errors[100]) < np.array([1e-4, 2e-4, 3e-4]))
    # Second order in the spacing without rotation.
    ratio = errors[20] / errors[40]
    assert np.all((ratio > 3.5) & (ratio < 4.5))
    # Dimensional: scales as sqrt(EI/ρ̃)/L².
    m, ei, ln = wecode.beams.uniform_beam_stations(3e7, 150.0, 22.0, 100)
    np.testing.assert_allclose(wecode.beams.myklestad_frequencies(m, ei, ln, 0.0, 3),
                               wecode.beams.cantilever_frequencies(3e7, 150.0, 22.0, 3), rtol=3e-4)


@pytest.mark.equation("4.33a", "4.33b", "4.34", "4.35", "4.36", "4.37", "4.38")
def test_non_rotating_mode_shapes_against_euler():
    m, ei, ln = unit_beam(100)
    modes = wecode.beams.myklestad_modes(m, ei, ln, 0.0, 3)
    x_over_l = 1.0 - wecode.beams.station_radii(ln)          # radius 1 - position from the tip
    x_from_root = wecode.beams.station_radii(ln)
    for k in range(3):
        euler = wecode.beams.cantilever_mode_shape(k + 1, x_from_root)
        # Normalised to 1 at the outermost mass (station 1), as the Myklestad shapes are.
        np.testing.assert_allclose(modes.deflection[k], euler / euler[0], atol=2e-3)
    assert x_over_l[0] == pytest.approx(0.005)


@pytest.mark.equation("4.33a", "4.33b", "4.34", "4.35", "4.36", "4.37", "4.38")
def test_rotating_uniform_beam_against_wright_bir():
    ref = wecode.beams.rotating_uniform_beam_reference()
    speeds, table = ref["rotor_speed"], ref["frequencies"]
    f200 = wecode.beams.myklestad_frequencies(*unit_beam(200), speeds, 3)
    f400 = wecode.beams.myklestad_frequencies(*unit_beam(400), speeds, 3)
    assert f200.shape == (13, 3)
    assert np.max(np.abs(f200 / table - 1)) < 2.5e-3
    assert np.max(np.abs(f400 / table - 1)) < 1.3e-3
    # The rotating error is first order in the spacing (the element relations (4.36)-(4.37)
    # take the moment linear along a section); Richardson extrapolation removes it.
    extrapolated = 2 * f400 - f200
    np.testing.assert_allclose(extrapolated, table, rtol=1.5e-4, atol=6e-4)
    # Centrifugal stiffening: frequencies rise with the rotor speed.
    assert np.all(np.diff(f200, axis=0) > 0)


def test_fem_against_wright_bir():
    # The independent method itself, against the published table.
    ref = wecode.beams.rotating_uniform_beam_reference()
    fem = np.array([wecode.beams.fem_beam_frequencies(1.0, 1.0, 1.0, n_elements=30, rotor_speed=s,
                                                      n_modes=3)
                    for s in ref["rotor_speed"]])
    np.testing.assert_allclose(fem, ref["frequencies"], rtol=0, atol=6e-4)


@pytest.mark.equation("4.33a", "4.33b", "4.34", "4.35", "4.36", "4.37", "4.38")
def test_tapered_rotating_blade_against_finite_elements():
    blade = dict(length=20.0, mass_per_length_root=120.0, mass_per_length_tip=30.0,
                 EI_root=2.0e7, EI_tip=1.0e6)
    ne = 100
    r = (np.arange(ne) + 0.5) / ne
    ei_fem = blade["EI_root"] + (blade["EI_tip"] - blade["EI_root"]) * r
    rho_fem = (blade["mass_per_length_root"]
               + (blade["mass_per_length_tip"] - blade["mass_per_length_root"]) * r)
    stations = wecode.beams.tapered_beam_stations(**blade, n_masses=200)
    speeds, tols = (0.0, 2.0, 5.0), (2e-4, 1e-3, 2e-3)
    myk = wecode.beams.myklestad_frequencies(*stations, speeds, 3)      # all speeds in one call
    for row, speed, tol in zip(myk, speeds, tols):
        fem = wecode.beams.fem_beam_frequencies(ei_fem, rho_fem, blade["length"], rotor_speed=speed,
                                                n_modes=3)
        np.testing.assert_allclose(row, fem, rtol=tol)
    # With a hub radius the tension (and the frequencies) rise further.
    st = wecode.beams.tapered_beam_stations(**blade, n_masses=100)
    assert np.all(wecode.beams.myklestad_frequencies(*st, 3.0, 3, hub_radius=2.0)
                  > wecode.beams.myklestad_frequencies(*st, 3.0, 3))
    fem_hub = wecode.beams.fem_beam_frequencies(ei_fem, rho_fem, 20.0, rotor_speed=3.0, n_modes=3,
                                                hub_radius=2.0)
    np.testing.assert_allclose(wecode.beams.myklestad_frequencies(*stations, 3.0, 3, hub_radius=2.0),
                               fem_hub, rtol=2e-3)


@pytest.mark.equation("4.33a", "4.33b", "4.34", "4.35", "4.36", "4.37", "4.38")
def test_no_frequency_skipped_or_repeated():
    # Many modes of a coarse, strongly non-uniform rotating beam, against an independent dense
    # scan of the determinant computed from two explicit passes of the sequence.
    rng = np.random.default_rng(7)
    n = 12
    m, ei, ln = rng.uniform(0.2, 5, n), rng.uniform(0.3, 20, n), rng.uniform(0.05, 0.2, n)
    # (The top modes of a lumped model are ill-conditioned; ask for 9 of the 12.)
    freqs = wecode.beams.myklestad_frequencies(m, ei, ln, 2.0, 9)
    assert np.all(np.diff(freqs) > 0)
    top = 1.02 * freqs[-1]

    def delta(w):
        p1 = wecode.beams.myklestad_sequence(w, m, ei, ln, 2.0, y1=1.0, theta1=0.0)
        p2 = wecode.beams.myklestad_sequence(w, m, ei, ln, 2.0, y1=0.0, theta1=1.0)
        return p1.deflection[..., -1] * p2.slope[..., -1] - p2.deflection[..., -1] * p1.slope[..., -1]

    grid = np.linspace(0, top, 20001)
    k = np.flatnonzero(np.diff(np.sign(delta(grid))) != 0)
    assert k.size == 9
    # The scan cannot have merged two roots: neighbouring sign changes lie many cells apart.
    assert np.min(np.diff(np.concatenate([[0], k]))) > 50
    # Each sign change refined by a scalar root finder on the same explicit determinant.
    roots = [optimize.brentq(lambda w: float(delta(w)), grid[j], grid[j + 1], xtol=1e-13,
                             rtol=1e-13) for j in k]
    np.testing.assert_allclose(freqs, roots, rtol=1e-6)  # top modes: cancellation ~1e-7
    # The vectorised rotor-speed sweep equals one call per speed.
    sweep = wecode.beams.myklestad_frequencies(m, ei, ln, [0.0, 1.0, 3.0], 4)
    for row, s in zip(sweep, (0.0, 1.0, 3.0)):
        np.testing.assert_allclose(row, wecode.beams.myklestad_frequencies(m, ei, ln, s, 4),
                                   rtol=1e-12)


@pytest.mark.bad_input("4.38")
def test_cannot_bracket_says_so(monkeypatch):
    m, ei, ln = unit_beam(10)
    wecode.beams.myklestad_residual(1.0, m, ei, ln)
    monkeypatch.setattr(mk, "_determinant", lambda omega, co: np.ones_like(omega))
    with pytest.raises(RuntimeError, match="could not bracket 3"):
        wecode.beams.myklestad_frequencies(m, ei, ln, 0.0, 3)


@pytest.mark.bad_input("4.33a", "4.33b", "4.34", "4.35", "4.36", "4.37", "4.38")
@pytest.mark.parametrize("kwargs, name", [
    (dict(masses=[1.0, 0.0], EI=1.0, lengths=1.0), "masses"),
    (dict(masses=[1.0, -1.0], EI=1.0, lengths=1.0), "masses"),
    (dict(masses=[1.0, 1.0], EI=[1.0, 0.0], lengths=1.0), "EI"),
    (dict(masses=[1.0, 1.0], EI=1.0, lengths=[1.0, -0.5]), "lengths"),
    (dict(masses=[1.0, 1.0], EI=[1.0, 1.0, 1.0], lengths=1.0), "same length"),
    (dict(masses=[1.0, 1.0, 1.0], EI=1.0, lengths=[1.0, 1.0]), "same length"),
    (dict(masses=[1.0, 1.0], EI=1.0, lengths=1.0, n_modes=0), "n_modes"),
    (dict(masses=[1.0, 1.0], EI=1.0, lengths=1.0, n_modes=1.5), "n_modes"),
    (dict(masses=[1.0, 1.0], EI=1.0, lengths=1.0, n_modes=3), "n_modes"),
    (dict(masses=[1.0, 1.0], EI=1.0, lengths=1.0, rotor_speed=-1.0), "rotor_speed"),
    (dict(masses=[1.0, 1.0], EI=1.0, lengths=1.0, rotor_speed=100.0, n_modes=1),
     "rotor_speed"),
    (dict(masses=[1.0, 1.0], EI=1.0, lengths=1.0, hub_radius=-1.0), "hub_radius"),
])
def test_myklestad_bad_input(kwargs, name):
    wecode.beams.myklestad_frequencies([1.0, 1.0], 1.0, 1.0, n_modes=2)
    with pytest.raises(ValueError, match=name):
        wecode.beams.myklestad_frequencies(**kwargs)


@pytest.mark.parametrize("call, name", [
    (lambda: wecode.beams.uniform_beam_stations(1.0, 1.0, 1.0, 0), "n_masses"),
    (lambda: wecode.beams.uniform_beam_stations(1.0, 0.0, 1.0, 5), "mass_per_length"),
    (lambda: wecode.beams.tapered_beam_stations(1.0, 1.0, 1.0, 1.0, -1.0, 5), "EI_tip"),
    (lambda: wecode.beams.fem_beam_frequencies(1.0, 1.0, 1.0, n_elements=2, n_modes=5), "n_modes"),
    (lambda: wecode.beams.fem_beam_frequencies(1.0, 1.0, -1.0), "length"),
])
def test_station_helpers_bad_input(call, name):
    with pytest.raises(ValueError, match=name):
        call()
