"""``{wecode-exercise}``: an exercise of a chapter page, from its one text in wecode.exercises.

```{wecode-exercise} ex-3-10-2
```

writes sphinx-exercise's exercise (so the ``{solution-start} ex-3-10-2`` below it, the
student edition and the references work as before), titled "Exercise 3.10-2 (its title)" in
the numbering that the notebooks, ``exercises.check`` and the problem sets share, with

* the statement, :meth:`wecode.exercises.Exercise.text` with the book's parameters (the
  checker's numbers), its "(4.2)", "Figure 3.32", "Exercise 3.12-1" and "the Errata" made
  links;
* its level and the one line that checks it, with the parts of the answer.

The directive takes no content: the statement is written once, in ``wecode/exercises``.
"""
from __future__ import annotations

import re

from docutils import nodes
from docutils.statemachine import StringList
from sphinx_exercise.directive import ExerciseDirective
from sphinx_exercise.nodes import exercise_title


#: Cross-references written as plain text in the statement (which a notebook shows as is).
_LINKS = (
    (re.compile(r"\((\d)\.(\d+)\)"), r"[(\1.\2)](eq-\1-\2)"),
    (re.compile(r"\bFigure (\d)\.(\d+)\b"), r"[Figure \1.\2](fig-\1-\2)"),
    (re.compile(r"\bExercise (\d(?:\.\d+)+)-(\d+)\b"),
     lambda m: f"[Exercise {m[1]}-{m[2]}](ex-{m[1].replace('.', '-')}-{m[2]})"),
    (re.compile(r"\bthe Errata\b"), "the {doc}`Errata </book/errata>`"),
)


def link(text: str) -> str:
    """The statement with its equation, figure and exercise numbers made MyST links."""
    for pattern, repl in _LINKS:
        text = pattern.sub(repl, text)
    return text


def check_line(ex) -> str:
    """Markdown: the level, the line that checks the exercise, and the parts of the answer."""
    call = f'`exercises.check("{ex.label}", answer)`'
    if ex.free_text:
        return (f"*Level: {ex.level}.* A written answer: `exercises.rubric(\"{ex.label}\")` "
                "says what a full one contains.")
    if len(ex.parts) == 1:
        p = ex.parts[0]
        kind = {"vector": "list of numbers", "choice": "word"}.get(p.kind, "number")
        return f"*Level: {ex.level}.* Check it: {call}, with `answer` a {kind}: {p.text}."
    parts = "\n".join(f"* `{p.name}`: {p.text}" for p in ex.parts)
    return f"*Level: {ex.level}.* Check it: {call}, with `answer` a dict of\n\n{parts}"


class WecodeExercise(ExerciseDirective):
    """sphinx-exercise's ``exercise``, whose label, title and text come from wecode.exercises."""

    has_content = False
    required_arguments = 1
    optional_arguments = 0
    option_spec = {"class": ExerciseDirective.option_spec["class"]}

    def run(self):
        from wecode import exercises
        label = self.arguments[0]
        try:
            ex = exercises.exercise(label)
        except KeyError as err:
            raise self.error(f"wecode-exercise: {err.args[0]}") from None
        text = link(ex.text()) + "\n\n" + check_line(ex)
        self.content = StringList(text.splitlines(), source=f"wecode.exercises:{label}")
        self.arguments = [ex.title]
        self.options = {**self.options, "label": label, "nonumber": True}
        self.name = "exercise"
        result = ExerciseDirective.run(self)
        title = f"Exercise {ex.number}"
        registered = self.env.sphinx_exercise_registry[label]["node"]
        for node in result[:1] + [registered]:
            first = node.children[0]
            if isinstance(first, exercise_title):
                first[0] = nodes.Text(title)
            node["title"] = title
            node["classes"].append("wecode-exercise")
        return result


def setup(app):
    app.setup_extension("sphinx_exercise")
    app.add_directive("wecode-exercise", WecodeExercise)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
