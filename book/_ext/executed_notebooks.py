"""Sphinx extension: render a chapter from its executed copy when that copy is current.

``make test`` runs every chapter under nbval and ``make book`` runs them two at a time; both write
executed copies into the folder named by ``SUSPENSION_LIB_EXECUTED_DIR``
(:mod:`suspension_lib.book.executed`). On ``source-read`` this extension swaps a notebook's text for the
notebook with its copy's outputs and ``execution_mode: off``, so MyST-NB does not execute it again. A
copy is used only if its stamp matches the notebook and the library as they are now
(:func:`~suspension_lib.book.executed.merge_outputs`); any other notebook is executed by MyST-NB as usual
(``execute_notebooks: force``), so a stale output can never reach the page. The page's download button
still serves the committed notebook (Sphinx copies the source file, not the text read).

``make book`` starts this build beside the executor (``SUSPENSION_LIB_EXECUTED_WAIT_S`` set): Sphinx starts
and reads the other pages meanwhile, and each chapter waits for its copy
(:func:`~suspension_lib.book.executed.wait_for_copy`) instead of being executed a second time.
"""
import json
import os
from pathlib import Path

from sphinx.util import logging

from suspension_lib.book import executed

logger = logging.getLogger(__name__)


def _use_executed_copy(app, docname, source):
    folder = os.environ.get(executed.EXECUTED_DIR_ENV)
    if not folder:
        return
    path = Path(app.env.doc2path(docname))
    if path.suffix != ".ipynb":
        return
    copy_path = Path(app.srcdir, folder, path.relative_to(app.srcdir))
    wait_s = os.environ.get(executed.WAIT_ENV)
    if wait_s and not copy_path.is_file():
        # `make book` runs the executor beside this build: wait for the chapter it is still running
        state = executed.wait_for_copy(copy_path, Path(app.srcdir, folder), float(wait_s))
        logger.info(f"[executed] {docname}: waited for the executor ({state})")
    if not copy_path.is_file():
        logger.info(f"[executed] {docname}: no executed copy, MyST-NB executes it")
        return
    try:
        merged = executed.merge_outputs(json.loads(source[0]), json.loads(copy_path.read_text("utf-8")),
                                        _fingerprint(app))
    except ValueError as reason:
        logger.info(f"[executed] {docname}: copy not used ({reason}), MyST-NB executes it")
        return
    source[0] = json.dumps(merged, ensure_ascii=False)
    logger.info(f"[executed] {docname}: outputs from {copy_path.relative_to(app.srcdir) if not Path(folder).is_absolute() else copy_path}")


def _fingerprint(app):
    if not hasattr(app, "_suspension_lib_fingerprint"):
        app._suspension_lib_fingerprint = executed.library_fingerprint()
    return app._suspension_lib_fingerprint


def setup(app):
    app.connect("source-read", _use_executed_copy)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "version": "1.0"}
