"""Sphinx extension for the student edition of the book (``make student-book``).

The student edition is the book built with sphinx-exercise's ``hide_solutions = True``
(``tools/book.py`` sets it).
sphinx-exercise 1.2.1 then drops every ``{solution}`` directive, but of a *gated* solution
(``{solution-start}`` ... ``{solution-end}``, the form every solution of this book takes,
because it holds code cells) it drops only the start: the cells and text up to
``{solution-end}`` stay on the page, and the ``solution-end`` node, which no builder can
write, fails the build.  Here ``{solution-start}`` leaves a marker instead, and a transform
removes everything from the marker to its ``{solution-end}``: the solution's code, outputs
and prose.  Without ``hide_solutions`` the extension does nothing.
"""
from __future__ import annotations

from docutils import nodes
from sphinx.transforms import SphinxTransform
from sphinx_exercise.directive import SolutionStartDirective
from sphinx_exercise.nodes import solution_end_node


class hidden_solution_start(nodes.Element):
    """Where a gated solution began (removed with the solution by :class:`DropGatedSolutions`)."""


class StudentSolutionStart(SolutionStartDirective):
    def run(self):
        result = super().run()       # records the start for sphinx-exercise's structure check
        if not self.env.app.config.hide_solutions:
            return result
        return [hidden_solution_start(target_label=self.arguments[0])]


class DropGatedSolutions(SphinxTransform):
    """Remove each hidden gated solution: its marker, what follows it, its ``solution-end``."""

    # after sphinx-exercise's CheckGatedDirectives (1), before MergeGatedSolutions (10)
    default_priority = 5

    def apply(self):
        for marker in list(self.document.findall(hidden_solution_start)):
            parent = marker.parent
            start = parent.index(marker)
            end = next((k for k in range(start, len(parent.children))
                        if isinstance(parent.children[k], solution_end_node)), None)
            if end is None:
                raise self.document.reporter.severe(
                    f"wecode_editions: the solution of {marker['target_label']} has no "
                    f"solution-end in the same block")
            for child in parent.children[start:end + 1]:
                parent.remove(child)


def setup(app):
    app.setup_extension("sphinx_exercise")
    app.add_node(hidden_solution_start)
    app.add_directive("solution-start", StudentSolutionStart, override=True)
    app.add_transform(DropGatedSolutions)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
