"""Each registry equation, compared once with the project's transcription of the seed.

``tests/data/equations.md`` is a copy of the transcription (``/work/shared/spec/equations.md``;
plain text with Unicode math, not LaTeX).  The two are written differently, so they are compared
through a small normaliser, :func:`signature`: the set of the numbers and the set of the symbols
(Latin and Greek letters) an equation uses, after

* TeX: ``\\varphi`` and ``\\phi`` read as φ, the other Greek commands as their letters;
  ``\\frac12`` as ``\\frac{1}{2}``; ``\\text{...}``, environments, spacing and every other command
  (``\\frac``, ``\\left``, ``\\cos`` ...) dropped; accents (``\\dot``, ``\\tilde``) dropped;
* the transcription: its comments (after two spaces, in parentheses), its notes
  (``*[reconstructed]*``, "as extracted:", "if C_T... :", ", with ...", "; then ..."),
  Unicode super- and subscripts read as digits, ½ as 1/2, accents dropped; the function names
  (cos, tan ...) are dropped on both sides.

The printed errors the package corrects (``wecode.errata``) are applied to the transcription's
signature first: what the erratum's printed form has and its correct form lacks is removed, what
the correct form adds is added.  Every remaining difference is listed in :data:`ACCEPTED` with
its reason; the test fails on a new difference and on an accepted one that is gone.
"""
from __future__ import annotations

import pathlib
import re
import unicodedata

import pytest

import wecode
from wecode.errata import all_errata

SPEC = pathlib.Path(__file__).parent / "data" / "equations.md"

_GREEK = {"varphi": "φ", "phi": "φ", "lambda": "λ", "sigma": "σ", "alpha": "α", "beta": "β",
          "theta": "θ", "omega": "ω", "Omega": "Ω", "pi": "π", "rho": "ρ", "xi": "ξ",
          "psi": "ψ", "varepsilon": "ε", "epsilon": "ε", "mu": "μ", "Delta": "Δ", "zeta": "ζ"}
_FUNCTIONS = r"(?:cosh|sinh|cos|sin|tan|cot|exp|max|sqrt|int|sum)"
_SUPER = {**{c: f"^{d}" for c, d in zip("⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "0123456789-")},
          **{c: f"_{d}" for c, d in zip("₀₁₂₃₄₅₆₇₈₉", "0123456789")}}


def _symbols_and_numbers(text: str) -> tuple[frozenset, frozenset]:
    text = re.sub(rf"(?<![A-Za-z]){_FUNCTIONS}(?![a-z])", " ", text).replace("Σ", " ")
    numbers = frozenset(re.findall(r"\d+(?:\.\d+)?", text))
    symbols = frozenset(re.findall(r"[A-Za-zα-ωΑ-Ω]", re.sub(r"\d", " ", text)))
    return numbers, symbols


def tex_signature(tex: str) -> tuple[frozenset, frozenset]:
    """Numbers and symbols of a LaTeX equation (the registry's, an erratum's)."""
    tex = re.sub(r"\\(?:begin|end)\{[^}]*\}|\\text\{[^}]*\}", " ", tex)
    tex = re.sub(r"\\[td]?frac(\w)(\w)", r"\\frac{\1}{\2}", tex)
    tex = re.sub(r"\\([A-Za-z]+)", lambda m: f" {_GREEK.get(m.group(1), '')} ", tex)
    return _symbols_and_numbers(tex)


def spec_signature(text: str) -> tuple[frozenset, frozenset]:
    """Numbers and symbols of a transcribed equation (plain text)."""
    text = re.sub(r"\s{2,}\(.*$|\*\[[^\]]*\]\*:?|as extracted:|^shear;|^in general|"
                  r"^if [^:]*:|,\s+with .*$|;\s+then .*$", " ", text.strip())
    text = text.replace("½", "1/2").translate(str.maketrans(_SUPER))
    text = "".join(c for c in unicodedata.normalize("NFD", text)
                   if unicodedata.category(c) != "Mn")
    return _symbols_and_numbers(text)


def transcription() -> dict[str, str]:
    """Equation number -> the transcription's text of it (its ``- (N) ...`` line).

    The transcription reconstructs the numbers (3.122) and (3.123) in prose: "recompute F_i from
    (3.120) with φ_{i,j}, then φ_{i,j+1} = θ_{p,i} + α_{i,j}".  They are read as (3.120)'s line
    and as that relation."""
    text = SPEC.read_text("utf-8")
    found = {}
    for m in re.finditer(r"^- \((\d\.\d+[ab]?)\) (.*)$", text, re.M):
        found.setdefault(m.group(1), m.group(2))
    found["3.122"] = found["3.120"]
    found["3.123"] = re.search(r"then (φ_\{i,j\+1\} = θ_\{p,i\} \+ α_\{i,j\})", text).group(1)
    return found


def expected_signature(number: str, text: str) -> tuple[frozenset, frozenset]:
    """The transcription's signature with the package's errata of ``number`` applied."""
    numbers, symbols = spec_signature(text)
    for e in all_errata():
        if e.number == number:
            (pn, ps), (cn, cs) = tex_signature(e.printed), tex_signature(e.correct)
            numbers, symbols = (numbers - (pn - cn)) | (cn - pn), (symbols - (ps - cs)) | (cs - ps)
    return numbers, symbols


def difference(number: str) -> dict[str, str]:
    """What the registry's equation has that the transcription (after errata) lacks ("+") and
    the reverse ("-"), numbers and symbols, as sorted strings; empty if they agree."""
    text = transcription()[number]
    (rn, rs), (sn, ss) = tex_signature(wecode.equation_info(number).latex), \
        expected_signature(number, text)
    out = {"+numbers": rn - sn, "-numbers": sn - rn, "+symbols": rs - ss, "-symbols": ss - rs}
    return {k: " ".join(sorted(v)) for k, v in out.items() if v}


#: Every difference between the registry and the transcription that is right, and why.
ACCEPTED = {
    "3.120": ({"+symbols": "f"}, "f_i names the exponent so that the equation fits a phone"),
    "3.122": ({"+symbols": "f j"}, "(3.120) at iteration j; f_{i,j} fits a phone"),
    "3.123": ({"-symbols": "F"}, "the erratum filed under (3.123) is the unnumbered final a_i "
                                 "that follows it (its note says so), not this relation"),
    "3.128": ({"+symbols": "f"}, "f_{i,j} names the exponent so that the equation fits a phone"),
    "3.132": ({"+symbols": "s"}, "s_{i,j} names the root's argument so that (3.132) fits a "
                                 "phone (it overflowed its box by 17 px)"),
    "3.157": ({"+symbols": "α"}, "α names the angle of attack, tan⁻¹[cos φ/(y + sin φ)], so "
                                 "that the equation fits a phone"),
    "3.174": ({"+numbers": "0 1 3", "+symbols": "a d"},
              "the registry states the conditions, C_{d,0} = 0 and a = 1/3, that the "
              "transcription gives in its comment"),
    "4.5": ({"-symbols": "d t"}, "the registry writes the time derivative with a dot"),
    "4.6": ({"-symbols": "d t"}, "the registry writes the time derivative with a dot"),
    "4.25": ({"+symbols": "D"}, "D names the root so that the equation fits a phone"),
    "4.26": ({"+numbers": "0", "+symbols": "π"}, "the registry states the range of the lag, "
                                                 "[0, π], that the function returns"),
    "4.27": ({"+symbols": "D"}, "D names the root so that the equation fits a phone"),
    "4.32": ({"-numbers": "22.03 3.516 61.70"},
             "the erratum of (4.32) corrects the printed roots, not the equation"),
    "4.35": ({"+symbols": "a b"}, "a_i and b_i split the fraction so that it fits a phone"),
    "4.38": ({"+numbers": "0"}, "y_n = 0: the transcription's comment says it must vanish"),
    "4.50": ({"+symbols": "μ", "-symbols": "B"}, "wecode integrates any mass per length μ(r); "
                                                 "the book's uniform blade has μ = m_B/R"),
    "4.57": ({"+numbers": "1", "+symbols": "Z"},
             "the registry states the ratio Z (≠ 1) that the function returns"),
    "4.61": ({"-numbers": "3", "-symbols": "B e g m r"},
             "the transcription appends the definitions of G and ε, which the registry gives "
             "in (4.74) and the erratum of G"),
}


def test_the_transcription_has_every_registered_equation():
    registered = {e.number for e in wecode.catalogue() if e.implemented}
    assert len(registered) == 146
    assert registered <= set(transcription()), sorted(registered - set(transcription()))


def test_the_normaliser_reads_both_spellings_alike():
    """The same equation, typed as TeX and as the transcription's text, has one signature;
    one wrong constant or symbol changes it."""
    tex = (r"a_{i,j+1} = \frac{1}{F_{i,j}}\left[0.143 + "
           r"\sqrt{0.0203 - 0.6427\,(0.889 - C_{T_r,i,j})}\right]")
    text = "a_{i,j+1} = (1/F_{i,j}) [0.143 + √(0.0203 − 0.6427 (0.889 − C_{T r,i,j}))]"
    assert tex_signature(tex) == spec_signature(text)
    assert tex_signature(tex.replace("0.6427", "0.6247")) != spec_signature(text)
    assert tex_signature(tex.replace("F_{i,j}", "G_{i,j}")) != spec_signature(text)
    assert tex_signature(r"\tfrac12\rho U^2\,\mathrm{d}\varphi") == spec_signature("½ ρ U² dφ")
    assert tex_signature(r"\ddot\beta + \tilde F") == spec_signature("β̈ + F̃")
    assert spec_signature("x = 1   (a comment with y)") == spec_signature("x = 1")


@pytest.mark.parametrize("number", sorted({e.number for e in wecode.catalogue() if e.implemented},
                                          key=wecode._registry.equation_sort_key))
def test_registry_equation_matches_the_transcription(number):
    accepted, reason = ACCEPTED.get(number, ({}, ""))
    assert difference(number) == accepted, (
        f"({number}) registry: {wecode.equation_info(number).latex!r}; transcription: "
        f"{transcription()[number]!r}; accepted: {accepted} ({reason})")
