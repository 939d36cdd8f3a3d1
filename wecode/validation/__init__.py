"""Validation cases: what each model of wecode was checked against, and how well it agreed.

Each case is a small function returning a :class:`ValidationCase` (model, equation numbers,
reference, quantity compared, the measured agreement, the conditions, the tolerance that the
test suite asserts, and the section of the book that discusses it).  The book's validation
page calls :func:`run_all` when it is built and ``tests/test_validation_cases.py`` asserts every
case, so the page shows exactly what the tests check.

>>> import wecode.validation as v
>>> case = v.run_case("bem-ingram-a")
>>> case.passed
True
"""
from __future__ import annotations

from ._case import (KINDS, SOURCE_TYPES, ValidationCase, case_functions, run_all, run_case,
                    validation_case)
from .limits import LIMITS, BadInput, Limit, bad_inputs, limits_of_validity
from .references import (BLEVINS_BETA_L, HODGES_RUTKOWSKI_MODE1, INGRAM_2011, TABLE_3_2,
                         TABLE_3_2_MISPRINTS)
from .table import (bad_input_markdown, book_equation_labels, kind_counts, limits_markdown,
                    validation_frame,
                    validation_markdown)
# The case modules register their cases with ._case when imported (imports run one way:
# _case <- case modules <- this package).
from . import hawt, vawt, beams, dynamics, derivations  # noqa: F401,E402

__all__ = ["KINDS", "SOURCE_TYPES", "kind_counts", "TABLE_3_2_MISPRINTS", "ValidationCase", "case_functions", "run_case", "run_all", "validation_case",
           "validation_frame", "validation_markdown", "limits_markdown", "book_equation_labels", "Limit", "LIMITS",
           "limits_of_validity", "BadInput", "bad_inputs", "bad_input_markdown", "INGRAM_2011", "TABLE_3_2", "HODGES_RUTKOWSKI_MODE1",
           "BLEVINS_BETA_L"]
