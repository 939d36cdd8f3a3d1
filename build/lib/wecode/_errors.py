"""The package's exceptions, one hierarchy.

The error policy: a call that has no answer as a whole raises (a subclass of
:class:`NoSolutionError`); a sweep in which only some points have no answer returns the others
and flags those points (a ``converged`` array, or NaN with a flag), never a silent NaN.
Bad input raises :class:`ValueError` naming the parameter and the allowed range.
"""
from __future__ import annotations

__all__ = ["NoSolutionError"]


class NoSolutionError(RuntimeError):
    """A model has no solution for the given inputs (no root, no convergence)."""
