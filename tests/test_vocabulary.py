"""One vocabulary across the package (issue 13): one name, one meaning; one name per quantity;
privates stay inside their topic; the error hierarchy; no deprecated names."""
from __future__ import annotations

import ast
import importlib
import inspect
import pathlib
import pkgutil
import warnings

import numpy as np
import pytest

import wecode
from wecode._topics import TOPICS

PACKAGE = pathlib.Path(wecode.__file__).parent



def _all_modules():
    """Every module of the package (derivations included; the command line excluded)."""
    names = [m.name for m in pkgutil.walk_packages([str(PACKAGE)], "wecode.")]
    return [importlib.import_module(n) for n in ["wecode"] + names
            if not n.endswith("__main__")]


def _exporters():
    """Each package or module that exports public names into wecode or a topic namespace."""
    out = {name: importlib.import_module(f"wecode.{name}") for name in TOPICS}
    out["airfoils"] = wecode.airfoils
    out["constants"] = wecode.constants
    return out


def test_all_is_unique_and_every_name_resolves():
    assert len(wecode.__all__) == len(set(wecode.__all__))
    for name in wecode.__all__:
        assert getattr(wecode, name) is not None, name


def test_one_name_one_meaning_across_topics():
    owners: dict[str, list[str]] = {}
    for topic, pkg in _exporters().items():
        for name in pkg.__all__:
            owners.setdefault(name, []).append(topic)
    exporters = _exporters()
    clashes = {name: topics for name, topics in owners.items() if len(topics) > 1
               and len({id(getattr(exporters[t], name)) for t in topics}) > 1}
    assert not clashes, clashes


def _public_callables(mod):
    for name in getattr(mod, "__all__", []):
        obj = getattr(mod, name, None)
        if inspect.isfunction(obj):
            yield name, obj
        elif inspect.isclass(obj) and obj.__module__.startswith("wecode"):
            for attr, value in vars(obj).items():
                if inspect.isfunction(value) and (attr == "__init__" or not attr.startswith("_")):
                    yield f"{name}.{attr}", value


def test_no_public_signature_names_air_density_rho_or_density():
    offenders = set()
    for mod in _all_modules():
        for qualname, func in _public_callables(mod):
            params = inspect.signature(inspect.unwrap(func)).parameters
            if {"rho", "density"} & set(params):
                offenders.add(f"{mod.__name__}.{qualname}")
    assert not offenders, sorted(offenders)


def test_constants_are_defined_once():
    from wecode import constants

    assert wecode.AIR_DENSITY is constants.AIR_DENSITY
    assert wecode.vawt.AIR_DENSITY is constants.AIR_DENSITY
    assert wecode.GRAVITY is constants.GRAVITY
    assert wecode.BETZ_LIMIT is constants.BETZ_LIMIT
    assert constants.BETZ_LIMIT == pytest.approx(16 / 27, rel=1e-15)
    defaults = {p.default for mod in _all_modules() for _, f in _public_callables(mod)
                for p in inspect.signature(inspect.unwrap(f)).parameters.values()
                if p.name in ("air_density",) and isinstance(p.default, float)}
    assert defaults <= {constants.AIR_DENSITY, 1.246}   # 1.246: the Phase VI test's density


def _literal_constants(path):
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and node.value in (1.225, 9.80665):
            yield node.lineno, node.value
        if (isinstance(node, ast.BinOp) and isinstance(node.op, ast.Div)
                and isinstance(node.left, ast.Constant) and isinstance(node.right, ast.Constant)
                and (node.left.value, node.right.value) in ((16, 27), (16.0, 27.0))):
            yield node.lineno, "16/27"


@pytest.mark.parametrize("path", sorted(p for p in PACKAGE.rglob("*.py")
                                        if p.name != "constants.py"),
                         ids=lambda p: str(p.relative_to(PACKAGE)))
def test_no_literal_constants_outside_constants_module(path):
    assert not list(_literal_constants(path))


# ------------------------------------------------------------------ privates stay private
def _module_name(path: pathlib.Path) -> str:
    rel = path.relative_to(PACKAGE.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _resolve(module: str, is_package: bool, node: ast.ImportFrom) -> str:
    if not node.level:
        return node.module or ""
    base = module.split(".") if is_package else module.split(".")[:-1]
    base = base[:len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def _private_imports():
    """(importer, source, name) for every ``from source import _name`` inside wecode."""
    found = []
    for path in sorted(PACKAGE.rglob("*.py")):
        module = _module_name(path)
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                source = _resolve(module, path.name == "__init__.py", node)
                for alias in node.names:
                    if alias.name.startswith("_") and not alias.name.startswith("__"):
                        sub = PACKAGE.parent.joinpath(*f"{source}.{alias.name}".split("."))
                        if sub.with_suffix(".py").is_file() or sub.is_dir():
                            # importing a private module: the module itself must be allowed
                            found.append((module, f"{source}.{alias.name}", "(module)"))
                        else:
                            found.append((module, source, alias.name))
    return found


def _allowed(importer: str, source: str) -> bool:
    # a private name may come only from a private module (its last part starts with "_") of
    # the package itself or of the importer's own topic, or from the importer's own package
    src = source.split(".")
    if importer.startswith("wecode.") and importer.count(".") >= 1:
        topic = ".".join(importer.split(".")[:2])
    else:
        topic = "wecode"
    if not src[-1].startswith("_"):
        return False
    owner = ".".join(src[:-1])
    return owner in ("wecode", topic)


def test_no_module_imports_a_private_name_from_outside_its_topics_private_module():
    bad = [f"{imp} imports {name} from {src}" for imp, src, name in _private_imports()
           if not _allowed(imp, src)]
    assert not bad, bad


def test_the_private_import_check_can_fail():
    # the check above sees the imports it is meant to forbid
    assert not _allowed("wecode.vawt.multiple_tube", "wecode.vawt.single_tube")
    assert not _allowed("wecode.beams.fem", "wecode.beams.cantilever")
    assert not _allowed("wecode.hawt.simplified", "wecode.vawt._common")
    assert _allowed("wecode.vawt.multiple_tube", "wecode.vawt._common")
    assert _allowed("wecode.errata", "wecode._registry")
    assert not _allowed("wecode.hawt.bem", "wecode.vawt._common")
    node = ast.parse("from .single_tube import _report").body[0]
    assert _resolve("wecode.vawt.multiple_tube", False, node) == "wecode.vawt.single_tube"


# ------------------------------------------------------------------ airfoils and angles
def test_vawt_does_not_import_hawt_and_airfoils_are_shared():
    for path in (PACKAGE / "vawt").glob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom):
                assert "hawt" not in (node.module or ""), path.name
    assert wecode.vawt.SymmetricLinearAirfoil.__mro__[1] is wecode.airfoils.LinearAirfoil
    assert wecode.LinearAirfoil is wecode.airfoils.LinearAirfoil
    assert isinstance(wecode.hawt.s809_airfoil(), wecode.airfoils.AirfoilLike)
    with pytest.raises(TypeError, match="cd"):
        wecode.airfoils.check_airfoil(type("OnlyLift", (), {"cl": lambda self, a: a})())


def test_lift_slopes_carry_their_unit():
    foil = wecode.LinearAirfoil(0.0, 0.1, 0.01)
    assert foil.cl_alpha_per_deg == 0.1
    assert foil.cl_alpha_per_rad == pytest.approx(0.1 * 180 / np.pi)
    # (3.137), per degree, and (3.165), per radian, give one lift curve
    alpha_deg = np.array([-4.0, 2.0, 7.0])
    np.testing.assert_allclose(
        wecode.airfoils.linear_lift_coefficient(alpha_deg, 0.0, foil.cl_alpha_per_deg),
        wecode.vawt.symmetric_lift_coefficient(np.radians(alpha_deg), foil.cl_alpha_per_rad),
        rtol=1e-14)


def test_functions_returning_degrees_end_in_deg():
    # Eq. (3.114) and (3.113): degrees in, degrees out
    assert wecode.hawt.section_pitch_deg(10.0, 4.0) == pytest.approx(6.0)
    assert wecode.hawt.twist_from_section_pitch_deg(6.0, 2.0) == pytest.approx(4.0)
    assert wecode.hawt.linear_twist_deg(1.0, 5.0, 2.0) == pytest.approx(8.0)


# ------------------------------------------------------------------ no deprecation layer
@pytest.mark.parametrize("module, old", [
    ("loads", "rotor_torque"), ("vawt", "rotor_torque"), ("vawt", "rotor_power"),
    ("vawt", "linear_lift_coefficient"), ("hawt", "section_pitch"),
    ("hawt", "twist_from_section_pitch"), ("hawt", "linear_twist"),
])
def test_aliases_of_before_the_first_release_are_gone(module, old):
    """0.1.0 was never released: its renamed names are not kept (issue 26)."""
    assert not hasattr(getattr(wecode, module), old)


def test_keywords_of_before_the_first_release_are_refused():
    with pytest.raises(TypeError, match="density"):
        wecode.vawt.mass_flow_per_height(2.0, 8.0, 0.2, density=1.1)
    with pytest.raises(TypeError, match="cl_alpha"):
        wecode.LinearAirfoil(0.3, cl_alpha=0.1, cd0=0.01)
    assert not hasattr(wecode.LinearAirfoil(0.3, 0.1, 0.01), "cl_alpha")
    assert not list(PACKAGE.rglob("_deprecation.py")) and not list(PACKAGE.rglob("_moved.py"))


# ------------------------------------------------------------------ one error hierarchy
def test_solver_failures_are_no_solution_errors():
    assert issubclass(wecode.NoSolutionError, RuntimeError)
    assert issubclass(wecode.vawt.NoMomentumSolutionError, wecode.NoSolutionError)
    assert wecode.vawt.NoMomentumSolutionError.__bases__ == (wecode.NoSolutionError,)
    assert issubclass(wecode.MyklestadConvergenceError, wecode.NoSolutionError)
    foil = wecode.vawt.SymmetricLinearAirfoil(2 * np.pi, 0.01)
    with pytest.raises(wecode.NoSolutionError, match="errors='flag'"):
        wecode.vawt.single_streamtube(np.array([3.0, 60.0]), 1.5, foil, errors="raise")
    flagged = wecode.vawt.single_streamtube(np.array([3.0, 60.0]), 1.5, foil)   # the default
    assert not flagged.converged.all() and np.isnan(flagged.cp[~flagged.converged]).all()


def test_no_deprecation_warning_from_the_package_itself():
    with warnings.catch_warnings():
        warnings.simplefilter("error", DeprecationWarning)
        wecode.vawt.single_streamtube(np.array([4.0]), 0.2,
                                      wecode.vawt.SymmetricLinearAirfoil(2 * np.pi, 0.01))
