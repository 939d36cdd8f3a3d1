"""Sphinx extension: the book's API reference, generated from the package's ``__all__``.

At ``builder-inited`` it writes one reStructuredText page per topic into ``book/api/`` (the
pages listed under ``book/api/index`` in ``_toc.yml``; the files are generated and ignored by
git).  Every name of each topic module's ``__all__`` (``wecode.hawt.Rotor``: the topic modules
are the API), of ``wecode.__all__`` (the cross-cutting names: ``wecode.equation``, the errors,
the airfoils, the constants), ``wecode.derivations.__all__`` and ``wecode.figures.__all__`` gets
an autodoc entry (numpydoc renders the docstrings), grouped by topic as the chapters are and,
inside a topic, by the module that defines it.  A renamed or added function therefore appears
at the next build.

Two kinds of links join the reference and the chapters; both are read from the sources, so
no page has to be edited by hand:

* each entry that implements a numbered equation says so and links the equation's label on the
  chapter page that shows it (``(eq-3-145)=``); a figure function links its figure
  (``fig-3-33``); an entry also lists the chapter pages whose code cells use it;
* each chapter page gets a box "Functions used on this page" with links to the entries of the
  names its code cells use (``wecode.X``, ``from wecode... import X``, ``figure("3.33")``),
  placed before its References section.

Offline builds cannot fetch the intersphinx inventories of numpy, pandas and matplotlib, so
their type names in signatures and attribute types are ignored by ``nitpick_ignore_regex``
(set below, at ``config-inited``); every reference to a wecode name must still resolve.
"""
from __future__ import annotations

import dataclasses
import importlib
import inspect
import pathlib
import re
import sys
from typing import Any

from docutils import nodes
from sphinx import addnodes

API_DIR = "book/api"

#: The topic pages: (page, title, package, chapter page docname).  Every exported name lands on
#: the page of the subpackage whose ``__all__`` holds it; ``wecode.__all__`` on "package".
TOPICS = [
    ("hawt", "Horizontal axis rotors (Sections 3.10-3.13)", "wecode.hawt", "book/hawt/index"),
    ("vawt", "Vertical axis rotors (Section 3.14)", "wecode.vawt", "book/vawt/index"),
    ("mechanics", "Basic mechanics (Section 4.3.1)", "wecode.mechanics", "book/mechanics/index"),
    ("vibrations", "Single degree of freedom vibrations (Section 4.3.2.1)", "wecode.vibrations",
     "book/vibrations/index"),
    ("beams", "Vibration of cantilevered beams (Section 4.3.2.2)", "wecode.beams",
     "book/beams/index"),
    ("loads", "Loads of the ideal rotor (Section 4.4.1)", "wecode.loads", "book/loads/index"),
    ("hinge_spring", "The hinge-spring flap model (Section 4.4.2)", "wecode.hinge_spring",
     "book/hinge_spring/index"),
    ("figures", "Figures", "wecode.figures", None),
    ("derivations", "Derivations (sympy)", "wecode.derivations", None),
    ("validation", "Validation cases and limits of validity", "wecode.validation",
     "book/reference/validation"),
    ("package", "Equations, constants, errors and errata", "wecode", None),
]

#: Modules of wecode's namespace documented on their own pages (the topic modules, the figures,
#: the derivations, the validation cases).
_OWN_PAGES = {package for _, _, package, _ in TOPICS if package != "wecode"}

# Type names of other libraries (no inventory offline) and of the standard library's typing
# helpers that autodoc writes into signatures and attribute types.
NITPICK_IGNORE_REGEX = [
    (r"py:.*", r"(numpy|np|pandas|pd|matplotlib|mpl|scipy|sympy|sp|numpy\.typing|npt)(\..+)?"),
    (r"py:.*", r"(typing|collections\.abc|types|dataclasses|functools|pathlib|enum)\..+"),
    (r"py:.*", r"(ArrayLike|NDArray|Callable|Iterator|Iterable|Sequence|Mapping|Any|Optional|"
               r"Union|Literal|Self|Path|Figure|Axes|DataFrame|Series|ndarray|Expr|Symbol)"),
    (r"py:class", r"(float|int|str|bool|dict|list|tuple|object|complex|None|"
                  r"array_like|optional|callable)"),
]


@dataclasses.dataclass
class Entry:
    name: str          # documented full name, e.g. "wecode.hawt.design_rotor"
    obj: Any
    kind: str          # "function", "class", "data", "module"
    module: str        # defining module, for grouping
    members: list[str] = dataclasses.field(default_factory=list)   # of a module entry


@dataclasses.dataclass
class Catalogue:
    pages: dict[str, list[tuple[str, str, list[Entry]]]]   # page -> [(group title, module, entries)]
    by_id: dict[int, str]                                  # id(obj) -> documented name
    names: set[str]


# ------------------------------------------------------------------ what is documented

def _kind(obj) -> str:
    if inspect.ismodule(obj):
        return "module"
    if inspect.isclass(obj):
        return "class"
    if callable(obj) and hasattr(obj, "__wrapped__") or inspect.isfunction(obj):
        return "function"
    return "data"


def _defining_module(obj, name: str, candidates: list[str]) -> str:
    """The module that defines ``obj`` (data: the first candidate module whose __all__ has it)."""
    if not inspect.ismodule(obj) and (inspect.isclass(obj) or callable(obj)):
        mod = getattr(inspect.unwrap(obj), "__module__", None)
        if mod:
            return mod
    found = [m for m in candidates + _submodules("wecode")
             if sys.modules.get(m) is not None and getattr(sys.modules[m], name, None) is obj
             and name in getattr(sys.modules[m], "__all__", ())
             and not hasattr(sys.modules[m], "__path__")]           # a module, not a package
    return found[0] if found else (candidates[0] if candidates else "wecode")


def _submodules(package: str) -> list[str]:
    return sorted(m for m in sys.modules if m.startswith(package + ".") and sys.modules[m])


def collect() -> Catalogue:
    import wecode
    import wecode.derivations
    import wecode.figures

    # The cross-cutting names of wecode's own namespace (equation, the errors, the airfoils,
    # the constants) come first and are documented once, as wecode.X; every topic's names are
    # documented under the topic module, wecode.<topic>.X (the topic modules are the API), except
    # an object that is already documented as wecode.X (e.g. wecode.hawt.Airfoil is
    # wecode.Airfoil).
    # A topic's own error (wecode.vawt.NoMomentumSolutionError, also wecode.NoMomentumSolutionError)
    # is documented on its topic's page, under the topic's name.
    topic_modules = tuple(f"{package}." for _, _, package, _ in TOPICS
                          if package not in ("wecode", "wecode.figures", "wecode.derivations"))
    raw: list[tuple[str, str, Any]] = []                     # (page, full name, object)
    for n in wecode.__all__:
        obj = getattr(wecode, n)
        if not inspect.ismodule(obj) and getattr(obj, "__module__", "").startswith(topic_modules):
            continue
        raw.append(("package", f"wecode.{n}", obj))
    top = {id(obj) for _, _, obj in raw if not isinstance(obj, (int, float))}
    for page, _, package, _ in TOPICS:
        if package in ("wecode", "wecode.figures", "wecode.derivations"):
            continue
        pkg = importlib.import_module(package)
        for n in pkg.__all__:
            obj = getattr(pkg, n)
            if id(obj) not in top:
                raw.append((page, f"{package}.{n}", obj))
    fig_names = getattr(wecode.figures, "__all__", None) or sorted(
        n for n in dir(wecode.figures) if not n.startswith("_")
        and not inspect.ismodule(getattr(wecode.figures, n)))
    for n in fig_names:
        raw.append(("figures", f"wecode.figures.{n}", getattr(wecode.figures, n)))
    for n in wecode.derivations.__all__:
        raw.append(("derivations", f"wecode.derivations.{n}", getattr(wecode.derivations, n)))

    pages: dict[str, dict[str, list[Entry]]] = {page: {} for page, *_ in TOPICS}
    by_id: dict[int, str] = {}
    names: set[str] = set()
    packages = {page: package for page, _, package, _ in TOPICS}
    for page, full, obj in raw:
        kind = _kind(obj)
        if kind == "module" and page == "package" and full in _OWN_PAGES:
            names.add(full)               # these modules have their own pages
            continue
        candidates = _submodules(packages[page]) if page != "package" else []
        module = full if kind == "module" else _defining_module(obj, full.rsplit(".", 1)[1],
                                                                candidates)
        pages[page].setdefault(module, []).append(Entry(full, obj, kind, module))
        names.add(full)
        if kind != "data" or not isinstance(obj, (int, float)):
            by_id.setdefault(id(obj), full)
    # A module on the package page documents only what is not documented elsewhere.
    for groups in pages.values():
        for entries in groups.values():
            for e in entries:
                if e.kind == "module":
                    e.members = [n for n in getattr(e.obj, "__all__", [])
                                 if id(getattr(e.obj, n)) not in by_id
                                 or by_id[id(getattr(e.obj, n))] == f"{e.name}.{n}"]
                    for n in e.members:
                        names.add(f"{e.name}.{n}")
                        by_id.setdefault(id(getattr(e.obj, n)), f"{e.name}.{n}")
    out = {}
    for page, groups in pages.items():
        out[page] = [(_group_title(mod), mod, entries) for mod, entries in groups.items()]
    return Catalogue(out, by_id, names)


def _group_title(modname: str) -> str:
    mod = sys.modules.get(modname)
    doc = inspect.getdoc(mod) if mod is not None else ""
    first = (doc or modname).strip().split("\n\n")[0].replace("\n", " ")
    first = re.sub(r"\s+", " ", first).rstrip(".")
    first = re.sub(r":(func|class|mod|data|obj|meth|attr):`~?([^`]+)`", r"\2", first)
    first = first.replace("``", "").replace("`", "")
    if len(first) > 90:
        first = first.split(":")[0].split(". ")[0]
    return first if len(first) <= 90 else first[:87].rsplit(" ", 1)[0] + " ..."


# ------------------------------------------------------------------ what the chapters show and use

@dataclasses.dataclass
class Sources:
    eq_labels: dict[str, str]          # "3.145" -> docname
    fig_labels: dict[str, str]         # "3.33" -> docname
    used: dict[str, list[str]]         # docname -> documented names used, in order
    titles: dict[str, str]


_CODE_CELL = re.compile(r"^(?P<fence>`{3,}|~{3,})\{code-cell\}[^\n]*\n(?P<body>.*?)^(?P=fence)[ \t]*$",
                        re.M | re.S)
#: ``(eq-3-145)=`` or ``{equation} 3.145`` (book/_ext/wecode_equations.py)
_EQ_LABEL = re.compile(r"^[ \t>]*(?:\(eq-|`{3,}\{equation\}[ \t]+)(\d+)[-.](\d+[ab]?)\)?=?[ \t]*$", re.M)
_FIG_LABEL = re.compile(r"(?:^[ \t]*:name:[ \t]*|^[ \t]*\()fig-(\d+)-(\d+)\b", re.M)
_FROM_IMPORT = re.compile(r"^[ \t]*from[ \t]+(wecode(?:\.\w+)*)[ \t]+import[ \t]+"
                          r"(\([^)]*\)|[^\n#]+)", re.M)
_IMPORT_AS = re.compile(r"^[ \t]*import[ \t]+(wecode(?:\.\w+)*)(?:[ \t]+as[ \t]+(\w+))?", re.M)
_FIGURE_CALL = re.compile(r"\bfigure\(\s*[\"']([\w.\-]+)[\"']")


def _resolve(path: str):
    """The object at a dotted path below ``wecode`` (None if there is none)."""
    parts = path.split(".")
    try:
        obj = importlib.import_module(parts[0])
    except ImportError:
        return None
    for i, part in enumerate(parts[1:], 1):
        if hasattr(obj, part):
            obj = getattr(obj, part)
        else:
            try:
                obj = importlib.import_module(".".join(parts[:i + 1]))
            except ImportError:
                return None
    return obj


def names_used(code: str, cat: Catalogue) -> list[str]:
    """Documented names that a chapter's code uses, in order of first use."""
    from wecode.figures import figure_info

    found: list[str] = []

    def add(obj):
        name = cat.by_id.get(id(obj))
        if name and name not in found and _kind(obj) != "module":
            found.append(name)

    aliases = {"wecode": "wecode"}
    for m in _IMPORT_AS.finditer(code):
        aliases[m.group(2) or m.group(1).split(".")[0]] = m.group(2) and m.group(1) or "wecode"
    for m in _FROM_IMPORT.finditer(code):
        for item in m.group(2).strip("()").split(","):
            bits = item.split()
            if not bits:
                continue
            name, alias = bits[0], bits[-1] if len(bits) == 3 and bits[1] == "as" else bits[0]
            obj = _resolve(f"{m.group(1)}.{name}")
            if obj is None:
                continue
            if inspect.ismodule(obj):
                aliases[alias] = obj.__name__
            else:
                add(obj)
    for alias, target in aliases.items():
        for m in re.finditer(rf"(?<![\w.]){re.escape(alias)}((?:\.[A-Za-z_]\w*)+)", code):
            chain = m.group(1).lstrip(".").split(".")
            for k in range(len(chain), 0, -1):
                obj = _resolve(".".join([target, *chain[:k]]))
                if obj is not None and id(obj) in cat.by_id:
                    add(obj)
                    break
    for m in _FIGURE_CALL.finditer(code):
        try:
            add(figure_info(m.group(1)).function)
        except KeyError:
            pass
    return found


def scan_sources(srcdir: pathlib.Path, cat: Catalogue) -> Sources:
    eq, fig, used, titles = {}, {}, {}, {}
    for path in sorted((srcdir / "book").rglob("*.md")):
        rel = path.relative_to(srcdir)
        if rel.parts[:2] == ("book", "api") or rel.parts[1].startswith("_"):
            continue
        docname = rel.with_suffix("").as_posix()
        text = path.read_text("utf-8")
        for m in _EQ_LABEL.finditer(text):
            eq.setdefault(f"{m.group(1)}.{m.group(2)}", docname)
        for m in _FIG_LABEL.finditer(text):
            fig.setdefault(f"{m.group(1)}.{m.group(2)}", docname)
        code = "\n".join(m.group("body") for m in _CODE_CELL.finditer(text))
        names = names_used(code, cat) if code else []
        if names:
            used[docname] = names
    return Sources(eq, fig, used, titles)


# ------------------------------------------------------------------ writing the pages

def _underline(text: str, char: str) -> str:
    return f"{text}\n{char * len(text)}"


def _data_doc(entry: Entry) -> str:
    from sphinx.pycode import ModuleAnalyzer

    attr = entry.name.rsplit(".", 1)[1]
    for modname in [entry.module] + _submodules("wecode"):
        try:
            docs = ModuleAnalyzer.for_module(modname).find_attr_docs()
        except Exception:  # noqa: BLE001 - a module without source
            continue
        if ("", attr) in docs:
            return "\n".join(docs[("", attr)]).strip()
    return ""


def _public_type(obj) -> type:
    """The type of ``obj``, or its first public base if the type itself is private."""
    return next(t for t in type(obj).__mro__ if not t.__name__.startswith("_"))


def _data_directive(entry: Entry) -> list[str]:
    obj = entry.obj
    kind = _public_type(obj)
    lines = [f".. py:data:: {entry.name}"]
    if isinstance(obj, (bool, int, float, str)):
        lines.append(f"   :value: {obj!r}")
    elif isinstance(obj, (tuple, dict)) and len(repr(obj)) <= 70:
        lines.append(f"   :value: {kind(obj)!r}")
    else:
        lines.append(f"   :type: {kind.__module__.split('.')[0]}.{kind.__name__}"
                     if kind.__module__ != "builtins" else f"   :type: {kind.__name__}")
    lines.append("")
    doc = _data_doc(entry) or f"A {kind.__name__} of the package."
    lines += ["   " + line if line else "" for line in doc.splitlines()]
    return lines


def _entry(entry: Entry) -> list[str]:
    if entry.kind == "function":
        return [f".. autofunction:: {entry.name}"]
    if entry.kind == "class":
        return [f".. autoclass:: {entry.name}", "   :members:", "   :show-inheritance:"]
    if entry.kind == "module":
        return ([f".. automodule:: {entry.name}"]
                + ([f"   :members: {', '.join(entry.members)}"] if entry.members
                   else ["   :no-members:"]))
    return _data_directive(entry)


_INTRO = {
    "figures": "Each function draws one figure and returns a :class:`matplotlib.figure.Figure`; "
               "``wecode.figures.figure(\"3.33\")`` calls it by number, and "
               "``wecode figure 3.33 -o fig.png`` writes it from the command line (the figure "
               "options of the command line are the keyword arguments below).",
    "derivations": "Each function derives closed forms with sympy and returns the expressions, "
                   "so that the chapters can show them and the tests can assert them.",
    "package": "The names of ``wecode`` itself, which every topic shares: the registry that "
               "finds an equation's function (and a figure) by its number, the constants, the "
               "one error hierarchy, the airfoils and the errata.  Everything else lives in "
               "its topic module (``wecode.hawt.Rotor``, ``wecode.beams.myklestad_modes``).",
}


def page_text(page: str, title: str, package: str, chapter: str | None,
              groups: list[tuple[str, str, list[Entry]]]) -> str:
    out = [".. This page is generated by book/_ext/wecode_api.py from the package's __all__;",
           "   edit the docstrings, not this file.", "", f".. _api-{page.replace('_', '-')}:", "",
           _underline(title, "="), ""]
    if page != "package":
        out += [f".. automodule:: {package}", "   :no-members:", "",
                ".. py:currentmodule:: None", ""]
    if chapter:
        out += [f"{'The chapter' if '/reference/' not in chapter else 'In the book'}: "
                f":doc:`/{chapter}`.  Every name here is importable from "
                f"``{package}`` (``{package}.NAME``).", ""]
    if page in _INTRO:
        out += [_INTRO[page], ""]
    out += [".. contents:: On this page", "   :local:", "   :depth: 1", ""]
    for group_title, module, entries in groups:
        out += [_underline(group_title, "-"), ""]
        if module != package and not module.startswith("wecode._") and module != "wecode":
            out += [f"Defined in ``{module}``.", ""]
        short = [e for e in entries if e.kind in ("function", "class")]
        if len(short) > 1:
            out += [".. autosummary::", "   :nosignatures:", ""]
            out += [f"   ~{e.name}" for e in short] + [""]
        for e in entries:
            out += _entry(e) + [""]
    return "\n".join(out).rstrip() + "\n"


def _write_if_changed(path: pathlib.Path, text: str) -> None:
    if not path.exists() or path.read_text("utf-8") != text:
        path.write_text(text, "utf-8")


# ------------------------------------------------------------------ Sphinx hooks

_STATE: dict[str, Any] = {}


def _builder_inited(app) -> None:
    srcdir = pathlib.Path(app.srcdir)
    cat = collect()
    src = scan_sources(srcdir, cat)
    _STATE.update(catalogue=cat, sources=src)
    used_on: dict[str, list[str]] = {}
    for docname, names in src.used.items():
        for n in names:
            used_on.setdefault(n, []).append(docname)
    _STATE["used_on"] = used_on
    outdir = srcdir / API_DIR
    outdir.mkdir(parents=True, exist_ok=True)
    for page, title, package, chapter in TOPICS:
        _write_if_changed(outdir / f"{page}.rst",
                          page_text(page, title, package, chapter, cat.pages[page]))


def _eq_ref(number: str, sources: Sources) -> str:
    label = f"eq-{number.replace('.', '-')}"
    return f":ref:`({number}) <{label}>`" if number in sources.eq_labels else f"({number})"


def _process_docstring(app, what, name, obj, options, lines) -> None:
    """Add the equations, the figure and the chapter pages of an entry after its summary."""
    if not _STATE or what not in ("function", "class", "method"):
        return
    from wecode.figures import registered_figures
    _FIGURES = registered_figures()
    from wecode import equation_info

    src: Sources = _STATE["sources"]
    extra: list[str] = []
    numbers = getattr(obj, "__wecode_equations__", None) or []
    if numbers:
        infos = [equation_info(n) for n in numbers]
        items = "; ".join(f"{_eq_ref(i.number, src)}: {i.title} (Section {i.section})"
                          for i in infos)
        extra.append(f"**Implements** Eq. {items}." if len(infos) == 1 else
                     f"**Implements** Eqs. {items}.")
    for info in _FIGURES.values():
        if info.function is obj:
            if info.number in src.fig_labels:
                ref = f":ref:`Figure {info.number} <fig-{info.number.replace('.', '-')}>`"
            else:
                ref = f"Figure {info.number}"
            extra.append(f"**Draws** {ref}: {info.caption}.")
    pages = _STATE["used_on"].get(name, [])
    if pages:
        extra.append("**Used on** " + ", ".join(f":doc:`/{p}`" for p in pages) + ".")
    if not extra:
        return
    # after the summary: the first blank line that follows text
    first = next((i for i, line in enumerate(lines) if line.strip()), len(lines))
    at = next((i + 1 for i in range(first, len(lines)) if not lines[i].strip()), None)
    if at is None:
        lines.append("")
        at = len(lines)
    block = []
    for e in extra:
        block += [e, ""]
    lines[at:at] = block


def _doctree_read(app, doctree) -> None:
    """On a chapter page, a box linking the API entries of the names its code uses."""
    if not _STATE:
        return
    names = _STATE["sources"].used.get(app.env.docname)
    if not names:
        return
    para = nodes.paragraph()
    para += nodes.Text("Functions and classes used on this page (API reference): ")
    for i, full in enumerate(names):
        if i:
            para += nodes.Text(", ")
        short = full.removeprefix("wecode.")
        kind = _kind(_resolve(full))
        ref = addnodes.pending_xref("", refdomain="py", reftype="obj", reftarget=full,
                                    refexplicit=True, refwarn=True)
        ref += nodes.literal(text=short + ("()" if kind == "function" else ""),
                             classes=["xref", "py", "py-obj"])
        para += ref
    para += nodes.Text(".")
    box = nodes.admonition(classes=["wecode-api-used", "seealso"])
    box += nodes.title(text="API reference")
    box += para
    sections = [s for s in doctree.findall(nodes.section)
                if s.children and isinstance(s[0], nodes.title)
                and s[0].astext().strip().lower() == "references"]
    if sections:
        ref_sec = sections[-1]
        ref_sec.parent.insert(ref_sec.parent.index(ref_sec), box)
    else:
        top = next(iter(doctree.findall(nodes.section)), doctree)
        top += box


def _owner_module(node):
    """The module whose docstring holds ``node`` ("docstring of wecode.hawt.bem.solve")."""
    while node is not None:
        m = re.search(r"docstring of ([\w.]+)", node.source or "")
        if m:
            parts = m.group(1).split(".")
            for k in range(len(parts), 0, -1):
                mod = sys.modules.get(".".join(parts[:k]))
                if mod is not None:
                    return mod
            return None
        node = node.parent
    return None


def _missing_reference(app, env, node, contnode):
    """Resolve a short wecode name the way Python would where it is written.

    Docstrings say ``:func:`solve``` for a function of their own module, which the reference
    documents under its public name (``wecode.solve``).  The target is looked up in the
    namespace of the module whose docstring holds it (the same object, so never a namesake of
    another topic), else matched by its last part against the documented names when exactly
    one has it.  What matches neither stays unresolved and fails the nitpicky build.
    """
    if node.get("refdomain") != "py" or not _STATE:
        return None
    cat: Catalogue = _STATE["catalogue"]
    target = node["reftarget"].lstrip("~.")
    name = None
    mod = _owner_module(node)
    if mod is not None:
        obj = mod
        for part in target.split("."):
            obj = getattr(obj, part, None)
            if obj is None:
                break
        if obj is not None:
            name = cat.by_id.get(id(obj))
        if name is None and target.startswith("wecode."):
            obj = _resolve(target)
            name = cat.by_id.get(id(obj)) if obj is not None else None
    if name is None:
        domain = env.get_domain("py")
        tail = "." + target.split(".", 1)[1] if target.startswith("wecode.") else "." + target
        last = "." + target.rsplit(".", 1)[-1]
        for suffix in dict.fromkeys([tail, "." + target, last]):
            # (autodoc also registers each class under its defining module, as an alias)
            cands = sorted(full for full, entry in domain.objects.items()
                           if full.startswith("wecode.") and full.endswith(suffix)
                           and not entry.aliased)
            if len(cands) > 1:          # a namesake on another page: the one on this page
                cands = [c for c in cands if domain.objects[c].docname == node["refdoc"]]
            if len(cands) == 1:
                name = cands[0]
                break
    if name is None:
        return None
    return env.get_domain("py").resolve_xref(env, node["refdoc"], app.builder, "obj", name,
                                             node, contnode)


def _config_inited(app, config) -> None:
    config.nitpick_ignore_regex = list(config.nitpick_ignore_regex) + NITPICK_IGNORE_REGEX
    # numpydoc: the class pages list their members in full (autodoc :members:) instead of
    # numpydoc's autosummary tables; parameter types stay plain text (no cross-references to
    # numpy's inventory, which an offline build does not have).
    config.numpydoc_show_class_members = False
    config.numpydoc_class_members_toctree = False
    config.autodoc_member_order = "bysource"
    config.autosummary_generate = False


def setup(app):
    app.setup_extension("sphinx.ext.autodoc")
    app.setup_extension("sphinx.ext.autosummary")
    app.connect("config-inited", _config_inited)
    app.connect("builder-inited", _builder_inited)
    app.connect("autodoc-process-docstring", _process_docstring, priority=600)
    app.connect("doctree-read", _doctree_read)
    app.connect("missing-reference", _missing_reference)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
