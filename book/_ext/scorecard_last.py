"""Sphinx extension: read (and so execute) the scorecard page after every chapter.

The scorecard notebook is generated from the check records that the chapter
notebooks write while they execute. Sphinx reads documents in sorted order,
which would put ``book/scorecard`` before ``chapters/...``; this extension moves
it to the end of the reading list (the ``env-before-read-docs`` event allows
reordering in place) and marks it outdated on every build so that it always
reflects the chapters just executed.
"""

SCORECARD = "book/scorecard"


def _read_scorecard_last(app, env, docnames):
    if SCORECARD in docnames:
        docnames.remove(SCORECARD)
        docnames.append(SCORECARD)


def _always_outdated(app, env, added, changed, removed):
    return [SCORECARD] if SCORECARD in env.found_docs and SCORECARD not in added | changed else []


def setup(app):
    app.connect("env-get-outdated", _always_outdated)
    app.connect("env-before-read-docs", _read_scorecard_last)
    return {"parallel_read_safe": False, "parallel_write_safe": True, "version": "1.0"}
