"""The checks at the edges of their tolerances, part by part, and the hints they give.

``TOLERANCES`` is the specification of every numeric part's tolerance, ``|x - ref| <= atol +
rtol |ref|`` (typed here, not read from the catalogue): a value just inside passes, one just
outside fails, so a tolerance made looser or tighter in wecode/exercises fails here.  A vector
with one wrong entry fails; a partly filled answer is graded part by part; the seeded
parameters are pinned; the hints name the slip (a per cent given as a fraction is never called
radians), say "close" only near the right value, and follow the lecturer's switch for a printed
misprint.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from wecode import exercises

#: (atol, rtol) of every numeric part: the course's specification.
TOLERANCES = {
    "ex-3-1-1": dict(cp=(0.002, 0), ct=(0.002, 0), power_kw=(0, 0.005), thrust_kn=(0, 0.005)),
    "ex-3-1-2": dict(a=(0.002, 0), cp=(0.001, 0), power_kw=(0, 0.005)),
    "ex-3-1-3": dict(wake_speed_ratio=(0.002, 0), area_ratio=(0, 0.005)),
    "ex-3-1-4": dict(a=(0.001, 0), a_prime=(0, 0.01)),
    "ex-3-1-5": dict(cp=(0.001, 0), percent_of_betz=(0.2, 0)),
    "ex-3-1-6": dict(tsr=(0, 0.005)),
    "ex-3-10-1": dict(cp=(0.002, 0), cp_no_tip_loss=(0.002, 0)),
    "ex-3-10-2": dict(chord_ratio=(0, 0.002), cp_new=(0.002, 0), cp_three=(0.002, 0),
                       cp_no_tip_loss=(0.002, 0)),
    "ex-3-10-3": dict(cp_max=(0.002, 0), tsr_at_max=(0.11, 0), chord_slope=(0.002, 0)),
    "ex-3-11-1": dict(alpha_deg=(0.02, 0), cl=(0.003, 0), a=(0.002, 0)),
    "ex-3-11-2": dict(alpha_deg=(0.02, 0), phi_deg=(0.02, 0), a=(0.002, 0)),
    "ex-3-11-3": dict(largest_difference_deg=(0.01, 0), largest_alpha_deg=(0.05, 0)),
    "ex-3-12-1": dict(cp_two=(0.001, 0), cp_three=(0.001, 0), percent=(0.1, 0)),
    "ex-3-12-2": dict(best_tsr=(0.02, 0), cp_max=(0.001, 0)),
    "ex-3-12-3": dict(lift_to_drag=(0, 0.01)),
    "ex-3-13-1": dict(torque=(0, 0.005), torque_no_tip_loss=(0, 0.005), percent=(0.2, 0)),
    "ex-3-13-2": dict(ratio=(0, 0.0002)),
    "ex-3-13-3": dict(percent_stalled=(1.5, 0)),
    "ex-3-14-1": dict(alpha_exact_deg=(0.05, 0), alpha_estimate_deg=(0.05, 0)),
    "ex-3-14-2": dict(tsr_opt=(0.01, 0), a=(0.002, 0), cp_max=(0.002, 0)),
    "ex-3-14-3": dict(tsr_opt=(0.02, 0), cp_max=(0.002, 0), cp_numerical=(0.002, 0)),
    "ex-4-3-1-1": dict(moment=(0, 0.005), stress=(0, 0.005)),
    "ex-4-3-1-2": dict(factor_same_load=(0, 0.002), factor_same_total=(0, 0.002)),
    "ex-4-3-1-3": dict(ratio=(0, 0.002), referred_inertia=(0, 0.005), frequency=(0, 0.005)),
    "ex-4-3-1-4": dict(yaw_rate_deg=(0, 0.005)),
    "ex-4-3-2-1-1": dict(omega_n=(0, 0.002), f_n=(0, 0.002), critical_damping=(0, 0.005)),
    "ex-4-3-2-1-2": dict(amplification_at_1=(0, 0.005), lag_deg_at_1=(0.1, 0),
                          amplification_at_r=(0, 0.01), lag_deg_at_r=(0.1, 0)),
    "ex-4-3-2-1-3": dict(xi=(0, 0.005)),
    "ex-4-3-2-1-4": dict(cycles=(0, 0.005)),
    "ex-4-3-2-2-1": dict(omega=(0, 0.002), f=(0, 0.002)),
    "ex-4-3-2-2-2": dict(factor=(0, 0.002)),
    "ex-4-3-2-2-3": dict(height=(0, 0.003)),
    "ex-4-3-2-2-4": dict(increase_percent=(0.05, 0), mode=(0, 0)),
    "ex-4-4-1-1": dict(thrust=(0, 0.005), flap_moment=(0, 0.005), flap_shear=(0, 0.005),
                        stress=(0, 0.005)),
    "ex-4-4-1-2": dict(thrust_ratio=(0, 0.002), torque_ratio=(0, 0.002),
                        flap_moment_ratio=(0, 0.002), edgewise_moment_ratio=(0, 0.002)),
    "ex-4-4-1-3": dict(rotor_speed_ratio=(0, 0.002), flap_moment_ratio=(0, 0.002),
                        torque_ratio=(0, 0.002), edgewise_moment_ratio=(0, 0.002),
                        edgewise_shear_ratio=(0, 0.002)),
    "ex-4-4-2-1": dict(Z=(0, 0.002), e=(0, 0.01), epsilon=(0, 0.01), I_b=(0, 0.005),
                        K_beta=(0, 0.005)),
    "ex-4-4-2-2": dict(with_offset=(0, 0.002), on_axis=(0, 0.002), percent=(0.05, 0)),
    "ex-4-4-2-3": dict(yaw_rate_deg=(0, 0.005)),
    "ex-4-4-2-4": dict(omega_nr=(0, 0.003), k_factor=(0, 0.005)),
    "ex-3-10-4": dict(local_tsr=(0, 0.002), phi_deg=(0.02, 0), chord=(0, 0.005)),
    "ex-3-10-5": dict(F=(0.002, 0)),
    "ex-3-10-6": dict(solidity=(0, 0.005), cl_required=(0.003, 0), a=(0.002, 0)),
    "ex-3-11-4": dict(a=(0.002, 0), a_prime=(0, 0.01)),
    "ex-3-11-5": dict(cl=(0.003, 0)),
    "ex-3-11-6": dict(phi_deg=(0.02, 0), alpha_deg=(0.02, 0)),
    "ex-3-12-4": dict(cp=(0.001, 0)),
    "ex-3-12-5": dict(cp_ideal=(0.001, 0), cp=(0.001, 0), percent=(0.2, 0)),
    "ex-3-12-6": dict(lift_to_drag=(0, 0.01)),
    "ex-3-13-4": dict(cd_max=(0.002, 0)),
    "ex-3-13-5": dict(chord_time=(0, 0.005), inflow_time=(0, 0.005)),
    "ex-3-13-6": dict(torque=(0, 0.005), ratio=(0, 0.005), square_law=(0, 0.002)),
    "ex-3-14-4": dict(w_over_u=(0.002, 0)),
    "ex-3-14-5": dict(tsr_opt=(0.01, 0), a=(0.002, 0), cp_max=(0.002, 0)),
    "ex-3-14-6": dict(alpha_deg=(0.05, 0)),
    "ex-4-3-1-5": dict(output_rpm=(0, 0.002), output_torque=(0, 0.005)),
    "ex-4-3-1-6": dict(energy=(0, 0.005), moment=(0, 0.005)),
    "ex-4-3-2-1-5": dict(omega_n=(0, 0.002), xi=(0, 0.005), omega_d=(0, 0.002)),
    "ex-4-3-2-1-6": dict(omega_n=(0, 0.002), f_n=(0, 0.002)),
    "ex-4-3-2-2-5": dict(f=(0, 0.003)),
    "ex-4-3-2-2-6": dict(ratio_longer=(0, 0.002), ratio_stiffer=(0, 0.002)),
    "ex-4-4-1-4": dict(torque=(0, 0.005), edgewise_moment=(0, 0.005)),
    "ex-4-4-1-5": dict(flap_moment=(0, 0.005)),
    "ex-4-4-1-6": dict(wall=(0, 0.005)),
    "ex-4-4-2-5": dict(I_b=(0, 0.005), K_beta=(0, 0.005), omega_r=(0, 0.002)),
    "ex-4-4-2-6": dict(e=(0, 0.01)),
    "extra-3-10-a": dict(pitch_deg=(0.01, 0), cp_max=(0.002, 0)),
    "extra-3-12-a": dict(cp_max=(0.001, 0), gains=(0.001, 0)),
    "extra-3-13-a": dict(torque_ar11=(0, 0.005), torque_ar5=(0, 0.005)),
    "extra-3-14-a": dict(tsr_opt=(0.01, 0), cp_max=(0.002, 0), cp_numerical=(0.002, 0)),
    "extra-4-3-1-a": dict(max_stress=(0, 0.005), x_max=(0.13, 0)),
    "extra-4-3-1-b": dict(braking_torque=(0, 0.005), energy=(0, 0.005)),
    "extra-4-3-1-c": dict(generator_rpm=(0, 0.002), inertia_factor=(0, 0.002)),
    "extra-4-3-2-1-a": dict(window_rpm=(0, 0.002), wall=(0, 0.005), amplification_3p=(0, 0.01)),
    "extra-4-3-2-1-b": dict(f_n=(0, 0.003), percent=(0.1, 0)),
    "extra-4-3-2-1-c": dict(amplification=(0, 0.005), cycles=(0, 0.01)),
    "extra-4-3-2-2-a": dict(rpm_3p=(0, 0.003), rpm_2p=(0, 0.003), ei_factor=(0, 0.005)),
    "extra-4-3-2-2-b": dict(error_40=(0.002, 0.02), stations=(0, 0)),
    "extra-4-3-2-2-c": dict(f_heavy=(0, 0.002)),
    "extra-4-4-2-a": dict(Z=(0, 0.002), e=(0, 0.01), omega_r=(0, 0.002), ratio_to_1p=(0, 0.002)),
    "extra-4-4-1-a": dict(thrust_factor=(0, 0.002), flap_moment_factor=(0, 0.002),
                           torque_factor=(0, 0.002), rotor_speed_factor=(0, 0.002)),
    "extra-4-4-2-b": dict(yaw_rate_deg=(0, 0.005)),
}

LABELS = exercises.labels(extras=True)


def _right(label) -> dict:
    ex = exercises.exercise(label)
    a = exercises.answer(label)
    return dict(a) if len(ex.parts) > 1 else {ex.parts[0].name: a}


def _numeric(label):
    return [p.name for p in exercises.exercise(label).parts if p.kind != "choice"]


def _tol(label, name, ref):
    atol, rtol = TOLERANCES[label][name]
    return atol + rtol * np.abs(np.asarray(ref, float))


def _grade(label, answer, **kw):
    return exercises.check(label, answer, **kw)


def test_the_specification_covers_every_numeric_part():
    assert set(TOLERANCES) == set(LABELS)
    for label in LABELS:
        assert set(TOLERANCES[label]) == set(_numeric(label)), label


EDGES = [(label, name) for label in LABELS for name in _numeric(label)]


@pytest.mark.parametrize("label, name", EDGES, ids=[f"{lab}:{n}" for lab, n in EDGES])
def test_just_inside_passes_and_just_outside_fails(label, name):
    right = _right(label)
    ref = np.asarray(right[name], float)
    tol = _tol(label, name, ref)
    tiny = 1e-9 * (1 + np.abs(ref))                    # for a part of zero tolerance
    for sign in (1, -1):
        inside = dict(right, **{name: (ref + sign * 0.9 * tol).tolist()})
        r = _grade(label, inside)
        assert r.parts[name], (sign, r.message)
        outside = dict(right, **{name: (ref + sign * np.maximum(1.1 * tol, tiny)).tolist()})
        r = _grade(label, outside)
        assert not r.parts[name] and not r.ok, (sign, r.message)
        # the other parts are graded on their own
        assert all(v for k, v in r.parts.items() if k != name), r.message


VECTORS = [(label, name) for label, name in EDGES
           if np.size(_right(label)[name]) > 1]


@pytest.mark.parametrize("label, name", VECTORS, ids=[f"{lab}:{n}" for lab, n in VECTORS])
def test_a_vector_with_one_wrong_entry_fails(label, name):
    right = _right(label)
    ref = np.asarray(right[name], float)
    tol = _tol(label, name, ref)
    assert len(VECTORS) >= 10
    for i in range(ref.size):
        for factor in (1.1, 3.0):
            wrong = ref.copy()
            wrong[i] += factor * np.atleast_1d(tol)[i]
            r = _grade(label, dict(right, **{name: wrong.tolist()}))
            assert not r.parts[name], (i, r.message)
            assert f"value {i + 1} is" in r.message or "this" in r.message, r.message


MULTI = [label for label in LABELS if len(exercises.exercise(label).parts) > 1]


@pytest.mark.parametrize("label", MULTI)
def test_a_partly_filled_answer_is_graded_part_by_part(label):
    right = _right(label)
    names = list(right)
    for name in names:
        partial = {k: (right[k] if k == name else None) for k in names}
        r = _grade(label, partial)
        assert r.parts == {k: k == name for k in names}, r.message
        assert f"1 of {len(names)} parts right" in r.message
        assert all(f"{k}: missing" in r.message for k in names if k != name)
        # and all but one right
        r = _grade(label, {k: v for k, v in right.items() if k != name})
        assert r.parts == {k: k != name for k in names} and not r.ok


def test_the_parts_argument_checks_only_those_parts():
    right = _right("ex-3-12-1")
    r = exercises.check("ex-3-12-1", dict(cp_two=right["cp_two"]), parts=["cp_two"])
    assert r.ok and r.parts == {"cp_two": True}


# ------------------------------------------------------------------------ seeded parameters
#: Seeded parameters, pinned: the docstring promises they are stable across runs and machines
#: (numpy's default_rng seeded with [seed, crc32(label)]).
PINNED = {
    ("ex-3-12-1", 1): {"tsr_two": 11.2, "tsr_three": 6.7, "lift_to_drag": 113},
    ("ex-3-12-1", 17): {"tsr_two": 10.8, "tsr_three": 7.3, "lift_to_drag": 101},
    ("ex-3-12-3", 17): {"tsr_two": 10.8, "tsr_three": 7.3, "lift_to_drag": 101},
    ("ex-4-4-2-1", 11): {"mass": 11100.0, "radius": 31.0, "omega_nr": 2.04, "omega_r": 2.68,
                         "rotor_speed": 1.69, "moment": 1e6, "new_speed": 2.0},
    ("ex-4-3-2-1-3", 4): {"r": 0.92, "target": 3.0},
    ("ex-3-14-1", 2): {"a": 0.25, "tsr": (3.0, 5.0)},
    ("ex-4-3-2-1-4", 5): {"xi": (0.02, 0.05, 0.08)},
    ("ex-4-3-1-1", 0): {"load": 500.0, "length": 28.0, "inertia": 7.1e-3, "c": 0.5},
    ("ex-3-10-2", 3): {"tsr": 8.0, "blades": 4},
}


@pytest.mark.parametrize("label, seed", sorted(PINNED))
def test_seeded_parameters_are_pinned(label, seed):
    got = exercises.params(label, seed)
    want = PINNED[(label, seed)]
    assert set(got) == set(want)
    for k, v in want.items():
        assert np.asarray(got[k], float) == pytest.approx(np.asarray(v, float), rel=1e-12), k
    # and the seeded answer is graded with the seed
    key = exercises.answer(label, seed=seed)
    assert exercises.check(label, key, seed=seed).ok


# ------------------------------------------------------------------------ hints
PERCENT = [(label, name) for label, name in EDGES
           if exercises.exercise(label).parts[[p.name for p in exercises.exercise(label).parts]
                                              .index(name)].text.endswith("[%]")]


@pytest.mark.parametrize("label, name", PERCENT, ids=[f"{lab}:{n}" for lab, n in PERCENT])
def test_a_per_cent_given_as_a_fraction_gets_the_per_cent_hint(label, name):
    assert len(PERCENT) >= 6
    right = _right(label)
    ref = np.asarray(right[name], float)
    three_digits = np.array([float(f"{x:.3g}") for x in np.atleast_1d(ref / 100)])
    for value in (ref / 100, three_digits.reshape(ref.shape)):
        r = _grade(label, dict(right, **{name: value.tolist()}))
        line = next(x for x in r.message.splitlines() if x.strip().startswith(f"- {name}:"))
        assert "a per cent is expected" in line, r.message
        assert "radians" not in r.message and "degrees" not in r.message
    r = _grade(label, dict(right, **{name: np.zeros_like(ref).tolist()}))
    assert "radians" not in r.message and not r.parts[name]


def test_generic_slips_are_named_by_ratio():
    cases = [  # (label, part, factor, words of the hint)
        ("ex-3-11-1", "alpha_deg", math.pi / 180, "in radians: degrees are expected"),
        ("ex-4-4-2-2", "with_offset", 1 / (2 * math.pi), "looks like Hz"),
        ("extra-4-3-2-2-c", "f_heavy", 2 * math.pi, "looks like rad/s: Hz"),
        ("ex-4-3-2-1-1", "omega_n", 1 / (2 * math.pi), "the value of 'f_n': swapped"),
        ("extra-4-3-1-c", "generator_rpm", 2 * math.pi / 60, "rad/s: rpm are expected"),
        ("ex-4-3-1-1", "moment", 1e-3, "kilo-units"),
        ("ex-4-3-1-1", "stress", 1e-6, "mega-units"),
        ("ex-3-10-3", "chord_slope", -1.0, "the sign is wrong"),
        ("ex-4-4-1-1", "stress", 2.0, "factor of 2 too large"),
        ("ex-4-3-1-4", "yaw_rate_deg", math.pi / 180, "in radians"),
        ("ex-3-11-1", "cl", 100.0, "looks like a per cent: a fraction"),
    ]
    for label, name, factor, words in cases:
        right = _right(label)
        value = np.asarray(right[name], float) * factor
        # rounded to three digits as a student would copy it
        shown = float(f"{float(value):.3g}")
        r = _grade(label, dict(right, **{name: shown}))
        assert words in r.message, (label, name, r.message)
    # a slip of units is named only for a part of that unit
    right = _right("ex-3-11-1")
    r = _grade("ex-3-11-1", dict(right, cl=right["cl"] * math.pi / 180))          # [-]
    assert "radians" not in r.message and "cl: it is too low" in r.message
    right = _right("ex-4-4-2-2")
    r = _grade("ex-4-4-2-2", dict(right, with_offset=right["with_offset"] * 0.01))  # [rad/s]
    assert "per cent" not in r.message and "with_offset: it is too low" in r.message
    right = _right("ex-3-13-1")
    r = _grade("ex-3-13-1", dict(right, percent=right["percent"] * 2 * math.pi))    # [%]
    assert "Hz" not in r.message and "percent: it is too high" in r.message
    # the ratio's tolerance is at most 10 %: 2.3 times the right value is not "a factor of 2"
    # even for a part whose own tolerance is 20 % of the value (0.01 deg of 0.047 deg)
    right = _right("ex-3-11-3")
    ref = np.asarray(right["largest_difference_deg"])
    assert _tol("ex-3-11-3", "largest_difference_deg", ref[0]) / ref[0] > 0.15
    r = _grade("ex-3-11-3", dict(right, largest_difference_deg=(ref * [2.3, 2, 2]).tolist()))
    assert "factor of 2" not in r.message and "value 1 is too high" in r.message, r.message
    r = _grade("ex-3-11-3", dict(right, largest_difference_deg=(ref * [2.08, 2, 2]).tolist()))
    assert "factor of 2 too large" in r.message, r.message
    # a ratio far from every factor names no slip
    right = _right("ex-4-3-1-1")
    r = _grade("ex-4-3-1-1", dict(right, moment=right["moment"] * 0.3))
    assert "moment: it is too low" in r.message


def test_close_only_within_three_tolerances():
    right = _right("ex-4-3-1-1")
    for k, close in ((2.5, True), (3.5, False), (10.0, False)):
        r = _grade("ex-4-3-1-1", dict(right, moment=right["moment"] * (1 + k * 0.005)))
        assert ("close:" in r.message) == close and ("a little" in r.message) == close, k


def _wilson_dropped(tsr, blades, ld):
    """(3.145) with the 1/(2B) of the drag term dropped, typed here."""
    first = 16 / 27 * tsr / (tsr + (1.32 + ((tsr - 8) / 20) ** 2) / blades ** (2 / 3))
    return first - 0.57 * tsr / ld


def test_a_dropped_term_is_named_not_called_close():
    right = _right("ex-3-12-1")
    cp2, cp3 = _wilson_dropped(10.0, 2, 85), _wilson_dropped(7.0, 3, 85)
    assert 1 < abs(cp2 - right["cp_two"]) / 0.001 < 3          # within three tolerances
    lo, hi = sorted((cp2, cp3))
    r = _grade("ex-3-12-1", dict(right, cp_two=cp2, cp_three=cp3, percent=100 * (hi - lo) / lo))
    assert "close" not in r.message and r.message.count("you dropped the 1/(2B)") == 3, r.message
    # a value within three tolerances of the right one but nearer the slip (and outside the
    # slip's own tolerance) is not "close" either
    beyond = right["cp_two"] + 2.8 * 0.001 * np.sign(cp2 - right["cp_two"])
    assert 0.001 < abs(beyond - cp2) < abs(beyond - right["cp_two"]) < 0.003
    r = _grade("ex-3-12-1", dict(right, cp_two=beyond))
    assert not r.parts["cp_two"] and "close" not in r.message and "little" not in r.message
    assert "you dropped" not in r.message, r.message


def test_a_dropped_term_is_named_for_the_optimum_too():
    right = _right("ex-3-12-2")
    tsr = np.linspace(4.0, 20.0, 1601)
    dropped = [_wilson_dropped(tsr, 3, ld).max() for ld in (100, 50)]
    r = _grade("ex-3-12-2", dict(right, cp_max=dropped))
    assert not r.parts["cp_max"] and "you dropped the 1/(2B)" in r.message, r.message


def _printed(a):
    e = a["e"]
    return dict(a, I_b=a["I_b"] * (1 - e), K_beta=a["K_beta"] * (1 - e))


def test_the_printed_misprint_is_the_lecturers_switch(monkeypatch):
    from wecode.errata import all_errata
    assert "4.59" in {e.number for e in all_errata()}
    a = exercises.answer("ex-4-4-2-1")
    printed = _printed(a)
    monkeypatch.delenv("WECODE_PRINTED_ERRATA", raising=False)
    r = exercises.check("ex-4-4-2-1", printed)                      # the default: accepted
    assert r.ok and "accepted (see the note)" in r.message and "(4.59) as printed" in r.message
    r = exercises.check("ex-4-4-2-1", printed, printed_errata="refuse")
    assert not r.ok and r.parts == dict(Z=True, e=True, epsilon=True, I_b=False, K_beta=False)
    assert "misprint" in r.message and "(1 - e)^2" in r.message and "Errata" in r.message
    assert r.message.count("Integrating r^2 dm") == 1                # one note for both parts
    assert exercises.check("ex-4-4-2-1", a, printed_errata="refuse").ok
    # the course's setting, and the environment variable
    try:
        exercises.set_printed_errata("refuse")
        assert not exercises.check("ex-4-4-2-3", exercises.answer("ex-4-4-2-3")
                                   / (1 - a["e"])).ok
        eps = (5.6**2 - 5.0**2) / 2.4**2 - 1          # the blade of Section 2: e from Z
        e = 2 * eps / (3 + 2 * eps)
        yaw = exercises.answer("extra-4-4-2-b")
        assert not exercises.check("extra-4-4-2-b", yaw / (1 - e)).ok
        assert exercises.check("extra-4-4-2-b", yaw / (1 - e), printed_errata="accept").ok
        assert exercises.check("ex-4-4-2-1", printed, printed_errata="accept").ok
    finally:
        exercises.set_printed_errata(None)
    monkeypatch.setenv("WECODE_PRINTED_ERRATA", "refuse")
    assert not exercises.check("ex-4-4-2-1", printed).ok
    monkeypatch.setenv("WECODE_PRINTED_ERRATA", "sometimes")
    with pytest.raises(ValueError, match="WECODE_PRINTED_ERRATA"):
        exercises.check("ex-4-4-2-1", printed)
    with pytest.raises(ValueError, match="printed_errata"):
        exercises.check("ex-4-4-2-1", printed, printed_errata=True)
    with pytest.raises(ValueError, match="policy"):
        exercises.set_printed_errata("no")
