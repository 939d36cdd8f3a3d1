"""The equation registry: every equation findable by number, registered once, and tested."""
import pytest

import wecode
from wecode._registry import CATALOGUE, RegistryError, implements


def _generate_pages():
    from tools import pages

    return pages


def test_catalogue_is_every_numbered_equation_of_the_seed():
    assert len(CATALOGUE) == len(set(CATALOGUE)) == 69 + 32 + 2 + 43
    assert CATALOGUE[0] == "3.110" and CATALOGUE[68] == "3.178"
    assert "4.33" not in CATALOGUE and {"4.33a", "4.33b"} <= set(CATALOGUE)
    assert CATALOGUE[-1] == "4.76"


def test_equation_lookup_by_number():
    f = wecode.equation("3.145")
    assert f is wecode.hawt.wilson_max_power_coefficient
    assert wecode.equation("(3.145)") is f
    info = wecode.equation_info("3.145")
    assert info.section == "3.12" and info.implemented and info.latex


def test_unknown_and_unimplemented_numbers_give_clear_errors():
    with pytest.raises(KeyError, match="no equation '3.999'"):
        wecode.equation("3.999")
    unimplemented = [e.number for e in wecode.catalogue() if not e.implemented]
    if unimplemented:
        with pytest.raises(KeyError, match="not implemented yet"):
            wecode.equation(unimplemented[0])


def test_a_number_cannot_be_registered_twice():
    with pytest.raises(RegistryError, match="already registered"):
        implements("3.145", "again", "x")(lambda: None)


def test_only_numbers_of_the_seed_can_be_registered():
    with pytest.raises(RegistryError, match="not a numbered equation"):
        implements("3.109", "outside", "x")


def test_every_registered_equation_has_a_marked_test():
    tests = _generate_pages().equation_tests()
    untested = [e.number for e in wecode.catalogue() if e.implemented and not tests.get(e.number)]
    assert not untested, f"registered equations with no @pytest.mark.equation test: {untested}"


def test_marks_name_only_registered_equations():
    tests = _generate_pages().equation_tests()
    unknown = [n for n in tests if not wecode.equation_info(n).implemented]
    assert not unknown, f"tests are marked for equations that are not implemented: {unknown}"


def test_every_implemented_equation_has_title_and_latex():
    for e in wecode.catalogue():
        if e.implemented:
            assert e.title and e.latex, e.number
