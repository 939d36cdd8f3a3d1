"""The build-it-yourself track: checkers of student implementations, and their notebooks.

The model answers pass; deliberately wrong implementations, each a known slip, fail with the
hint for that slip; the notebooks in notebooks/build have the stub, the model answer (tagged
``solution``) and the check, and their stored check output says the model answer is right.
"""
from __future__ import annotations

import inspect
import json
import pathlib

import numpy as np
import pytest

from wecode import exercises
from wecode.exercises import build

ROOT = pathlib.Path(__file__).resolve().parents[1]
BUILD_NOTEBOOKS = sorted((ROOT / "notebooks" / "build").glob("*.ipynb"))


def typed_by_a_student(name):
    """The model answer's source, run in a namespace of its own (as a notebook cell does)."""
    namespace = {"np": np, "__name__": "__main__"}
    exec(inspect.getsource(exercises.reference(name)), namespace)
    return namespace[name]


def test_five_implementations_and_their_model_answers_pass():
    names = exercises.implementations()
    assert {"bem_element", "simplified_alpha", "streamtube", "myklestad_determinant",
            "flap_rhs"} <= set(names)
    for name in names:
        result = exercises.check_implementation(name, typed_by_a_student(name))
        assert result.ok, result.message
        assert "right" in result.message
        # wecode's own function is refused: the point is to write one
        own = exercises.check_implementation(name, exercises.reference(name))
        assert not own.ok and "write your own" in own.message
    with pytest.raises(KeyError, match="unknown implementation"):
        exercises.reference("nope")


def test_model_answers_agree_with_independent_limits():
    from wecode import hawt, beams
    # the simplified quadratic with F = 1 is the simplified method without tip loss
    foil = hawt.naca4415_wf1_airfoil()
    res = hawt.simplified_element(foil, 5.25, 0.05, 1.0, tip_loss=False)
    alpha = build.simplified_alpha(5.25, 0.05, 1.0, foil.cl0, foil.cl_alpha_per_rad)
    assert np.degrees(alpha) == pytest.approx(float(res["alpha_deg"]), abs=1e-9)
    # Myklestad: a uniform cantilever at rest tends to (4.31), (beta L)^2 = 3.516, 22.03
    masses, ei, ln = beams.uniform_beam_stations(1.5e7, 75.0, 20.0, 40)
    case = dict(masses=masses, EI=ei, lengths=ln, rotor_speed=0.0)
    scale = np.sqrt(1.5e7 / 75.0) / 20.0**2
    roots = build._roots(build.myklestad_determinant, case, 70 * scale)
    np.testing.assert_allclose(roots[:2] / scale, [3.5160, 22.0345], rtol=5e-3)
    # the flap equation: beta'' = -(Omega^2 (1 + eps) + G cos psi + K/I) beta, by hand
    out = build.flap_rhs(0.0, np.array([0.1, 0.0]), 2.0, 4.0, 0.1, 1.0)
    assert out[1] == pytest.approx(-(4.0 * 1.1 + 1.0 + 4.0) * 0.1)


def _bem_no_f(local_tsr, solidity, twist_deg, r_over_R, blades, cl0, cl_alpha_per_deg):
    a, ap = 1 / 3, 0.0
    for _ in range(1000):
        phi = np.arctan2(1 - a, (1 + ap) * local_tsr)
        cl = cl0 + cl_alpha_per_deg * (np.degrees(phi) - twist_deg)
        a_new = 1 / (1 + 4 * np.sin(phi) ** 2 / (solidity * cl * np.cos(phi)))
        ap_new = 1 / (4 * np.cos(phi) / (solidity * cl) - 1)
        a, ap = 0.5 * (a + a_new), 0.5 * (ap + ap_new)
    return a, ap


def _simplified(root_sign=1.0, tip=True, degrees=False, pitch_in_rad=False):
    def fn(local_tsr, solidity, section_pitch_deg, cl0, cl_alpha_per_rad, tip_loss=1.0):
        tp = section_pitch_deg if pitch_in_rad else np.radians(section_pitch_deg)
        d1 = np.cos(tp) - local_tsr * np.sin(tp)
        d2 = np.sin(tp) + local_tsr * np.cos(tp)
        k = 4 * (tip_loss if tip else 1.0) / solidity
        q1 = cl0 * d2 - k * np.sin(tp) * d1
        q2 = cl_alpha_per_rad * d2 + cl0 * d1 - k * (d1 * np.cos(tp) - d2 * np.sin(tp))
        q3 = cl_alpha_per_rad * d1 + k * d2 * np.cos(tp)
        alpha = (-q2 + root_sign * np.sqrt(q2**2 - 4 * q1 * q3)) / (2 * q3)
        return np.degrees(alpha) if degrees else alpha
    return fn


def _flap(eps=True, gravity=True, psi_deg=False):
    def fn(t, state, rotor_speed, spring_term, offset_term, gravity_term):
        psi = rotor_speed * t
        psi = np.degrees(psi) if psi_deg else psi
        acc = -(rotor_speed**2 * (1 + (offset_term if eps else 0.0))
                + (gravity_term if gravity else 0.0) * np.cos(psi) + spring_term) * state[0]
        return [state[1], acc]
    return fn


def _streamtube_closed_form(tsr, solidity, cl_alpha_per_rad, cd0, n_azimuth=144):
    from wecode import vawt
    a = float(vawt.high_tsr_induction(tsr, solidity, cl_alpha_per_rad))
    return a, 0.4


def _myklestad_at_rest(omega, masses, EI, lengths, rotor_speed=0.0):
    return build.myklestad_determinant(omega, masses, EI, lengths, 0.0)


def _myklestad_printed(omega, masses, EI, lengths, rotor_speed=0.0):
    return build._myklestad_variant(omega, masses, EI, lengths, rotor_speed, printed_434=True)


def _stub(*args, **kwargs):
    raise NotImplementedError("write me")


def _crashes(*args, **kwargs):
    return 1 / 0


WRONG = [
    ("bem_element", _bem_no_f, "your a ignores F"),
    ("simplified_alpha", _simplified(root_sign=-1.0), "other root"),
    ("simplified_alpha", _simplified(tip=False), "ignore F"),
    ("simplified_alpha", _simplified(degrees=True), "you returned degrees"),
    ("simplified_alpha", _simplified(pitch_in_rad=True), "radians vs degrees"),
    ("streamtube", _streamtube_closed_form, "closed-form estimate"),
    ("streamtube", _stub, "not written yet"),
    ("flap_rhs", _flap(eps=False), "ignores the offset"),
    ("flap_rhs", _flap(gravity=False), "no gravity term"),
    ("flap_rhs", _flap(psi_deg=True), "radians vs degrees"),
    ("flap_rhs", _crashes, "raised ZeroDivisionError"),
    ("myklestad_determinant", _myklestad_at_rest, "ignores the rotation"),
    ("myklestad_determinant", _myklestad_printed, "(4.34) as printed"),
]


@pytest.mark.parametrize("name, fn, hint", WRONG, ids=[f"{n}-{h}" for n, _, h in WRONG])
def test_a_known_slip_fails_with_its_hint(name, fn, hint):
    result = exercises.check_implementation(name, fn)
    assert not result.ok
    assert hint in result.message, result.message


def test_a_wrong_sign_of_a_prime_is_named():
    def fn(local_tsr, solidity, twist_deg, r_over_R, blades, cl0, cl_alpha_per_deg):
        return build._bem_variant(dict(local_tsr=local_tsr, solidity=solidity,
                                       twist_deg=twist_deg, r_over_R=r_over_R, blades=blades,
                                       cl0=cl0, cl_alpha_per_deg=cl_alpha_per_deg),
                                  ap_plus=True)
    result = exercises.check_implementation("bem_element", fn)
    assert not result.ok and "wrong sign in (3.133)" in result.message


def _tags(cell):
    return cell.get("metadata", {}).get("tags", [])


def test_the_track_has_five_notebooks_with_stub_model_answer_and_check():
    assert len(BUILD_NOTEBOOKS) >= 5
    used = set()
    for path in BUILD_NOTEBOOKS:
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        code = [c for c in cells if c["cell_type"] == "code"]
        checks = [c for c in code if "check_implementation(" in "".join(c["source"])]
        assert len(checks) == 1 and "check" in _tags(checks[0]), path.name
        name = "".join(checks[0]["source"]).split('"')[1]
        used.add(name)
        stub = [c for c in code if "NotImplementedError" in "".join(c["source"])
                and "solution" not in _tags(c)]
        solution = [c for c in code if "solution" in _tags(c)]
        assert len(stub) == 1 and f"def {name}(" in "".join(stub[0]["source"]), path.name
        assert len(solution) == 1, path.name
        # the model answer shown is the reference the tests check (one source)
        assert "".join(solution[0]["source"]).strip() == \
            inspect.getsource(exercises.reference(name)).strip(), path.name
        order = [code.index(c) for c in (stub[0], solution[0], checks[0])]
        assert order == sorted(order), path.name
        stored = "".join(o.get("data", {}).get("text/plain", "") if isinstance(
            o.get("data", {}).get("text/plain", ""), str) else
            "".join(o["data"]["text/plain"]) for o in checks[0]["outputs"])
        assert stored.startswith(f"{name}: right"), (path.name, stored)
    assert len(used) >= 3 and used <= set(exercises.implementations())
