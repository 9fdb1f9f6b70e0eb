"""Graded exercises: ``check("2.3", answer)`` in a chapter's "your turn" cell.

Each chapter's checkers live in ``chNN.py`` beside this file; see :mod:`._framework` for the machinery
and the contract every exercise meets (a reference answer, typical wrong answers, malformed answers).
"""

from __future__ import annotations

import importlib
import pkgutil

from ._framework import (HISTORY, NOT_ANSWERED, Exercise, MalformedAnswer, Verdict, all_exercises, as_array,
                         as_number, check, get, judge, numeric, register)

__all__ = ["check", "judge", "get", "all_exercises", "Exercise", "Verdict", "MalformedAnswer", "register",
           "numeric", "as_number", "as_array", "NOT_ANSWERED", "HISTORY"]

_LOADED = False
_LOADED_CHAPTERS: set = set()


def load_all() -> None:
    """Import every chapter module ``chNN`` so that its exercises are registered."""
    global _LOADED
    if _LOADED:
        return
    _LOADED = True
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda i: i.name):
        if info.name.startswith("ch"):
            importlib.import_module(f"{__name__}.{info.name}")


def load_chapter(number: str) -> None:
    """Import the chapter module of exercise ``number`` (``"5.1"`` -> ``ch05``) if it exists, so that a sheet's
    first :func:`check` imports what its own chapter needs rather than every chapter's checkers."""
    chapter = number.split(".")[0] if isinstance(number, str) else ""
    if _LOADED or not chapter.isdigit() or chapter in _LOADED_CHAPTERS:
        return
    _LOADED_CHAPTERS.add(chapter)
    name = f"ch{int(chapter):02d}"
    if any(info.name == name for info in pkgutil.iter_modules(__path__)):
        importlib.import_module(f"{__name__}.{name}")
