"""nbval on the chapters: keep each chapter's run so that the book renders it instead of running it again.

When ``SUSPENSION_LIB_EXECUTED_DIR`` is set (``make notebooks``, ``make test``), every chapter whose code
cells all ran without an error gets an executed copy in that folder, stamped with the notebook and the
library it ran with (:mod:`suspension_lib.book.executed`). The book build renders a chapter from its copy
only while that stamp is current; otherwise it executes the chapter itself.
"""
import json
import os
from pathlib import Path

import pytest

from suspension_lib.book import executed, explorers

# A run that renders only the first frame of each explorer is not one the book may show.
_OUT_DIR = (os.environ.get(executed.EXECUTED_DIR_ENV)
            if os.environ.get(explorers.FRAMES_ENV, "all") == "all" else None)
_ROOT = Path(__file__).resolve().parents[1]


def _is_nbval_cell(item) -> bool:
    return hasattr(item, "cell") and hasattr(item, "test_outputs") and hasattr(item.parent, "nb")


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if _OUT_DIR and _is_nbval_cell(item) and (report.failed or report.skipped):
        item.parent.executed_copy_refused = True


def pytest_runtest_teardown(item, nextitem):
    if not (_OUT_DIR and _is_nbval_cell(item)):
        return
    notebook_file = item.parent
    ran = getattr(notebook_file, "executed_outputs", None)
    if ran is None:
        ran = notebook_file.executed_outputs = []
    ran.append(item.test_outputs)
    if nextitem is not None and nextitem.parent is notebook_file:
        return
    if getattr(notebook_file, "executed_copy_refused", False) or any(out is None for out in ran):
        return
    path = Path(str(notebook_file.fspath)).resolve()
    source = json.loads(path.read_text(encoding="utf-8"))
    code_sources = [cell["source"] for cell in notebook_file.nb.cells if cell["cell_type"] == "code"]
    outputs = [executed.displayed_outputs(code, cell_outputs) for code, cell_outputs in zip(code_sources, ran)]
    copy = executed.executed_copy(source, outputs)
    target = Path(_OUT_DIR).resolve() / path.relative_to(_ROOT)
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_text(json.dumps(copy, ensure_ascii=False), encoding="utf-8")
