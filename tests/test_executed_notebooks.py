"""Executed copies: a chapter runs once and the book renders that run, never a stale one."""
import json

import nbformat
import pytest

from suspension_lib.book import executed


def _notebook(*cells):
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.cells = [nbformat.v4.new_code_cell(c) if not c.startswith("#") else nbformat.v4.new_markdown_cell(c)
                for c in cells]
    return json.loads(nbformat.writes(nb))


def _stream(text):
    return {"output_type": "stream", "name": "stdout", "text": text}


def test_fingerprint_follows_every_file_of_the_package(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "a.py").write_text("x = 1\n")
    (tmp_path / "data.json").write_text("{}")
    first = executed.library_fingerprint(tmp_path)
    (tmp_path / "sub" / "__pycache__").mkdir()
    (tmp_path / "sub" / "__pycache__" / "a.cpython-311.pyc").write_bytes(b"cache")
    assert executed.library_fingerprint(tmp_path) == first
    (tmp_path / "data.json").write_text('{"k": 1}')
    assert executed.library_fingerprint(tmp_path) != first
    with pytest.raises(ValueError, match="package_root"):
        executed.library_fingerprint(tmp_path / "missing")


def test_copy_is_merged_only_while_notebook_and_library_are_unchanged():
    source = _notebook("# Title", "print('a')", "1 + 1")
    copy = executed.executed_copy(source, [[_stream("a\n")], [
        {"output_type": "execute_result", "data": {"text/plain": "2"}, "metadata": {}, "execution_count": 7}]],
        fingerprint="lib-1")
    assert [c.get("execution_count") for c in copy["cells"]] == [None, 1, 2]
    assert copy["cells"][2]["outputs"][0]["execution_count"] == 2
    merged = executed.merge_outputs(source, copy, fingerprint="lib-1")
    assert merged["metadata"]["mystnb"] == {"execution_mode": "off"}
    assert merged["cells"][1]["outputs"] == [_stream("a\n")]
    nbformat.validate(nbformat.from_dict(merged))
    assert source["cells"][1]["outputs"] == []          # the notebook itself is untouched
    with pytest.raises(ValueError, match="stale"):
        executed.merge_outputs(source, copy, fingerprint="lib-2")
    edited = _notebook("# Title", "print('b')", "1 + 1")
    with pytest.raises(ValueError, match="stale"):
        executed.merge_outputs(edited, copy, fingerprint="lib-1")
    del copy["metadata"][executed.STAMP_KEY]
    with pytest.raises(ValueError, match="no stamp"):
        executed.merge_outputs(source, copy, fingerprint="lib-1")


def test_copy_needs_one_output_list_per_code_cell():
    with pytest.raises(ValueError, match="one entry per code cell"):
        executed.executed_copy(_notebook("1", "2"), [[]], fingerprint="x")
    with pytest.raises(ValueError, match="nbformat-4"):
        executed.stamp_for({"no": "cells"}, "x")


@pytest.mark.parametrize("source, shown", [("x = 1\nx;", False), ("x = 1\nx", True), ("x;  # quiet", False),
                                           ("f(\n  1);", False), ("s = 'a;'\ns", True)])
def test_closing_semicolon_hides_the_value_as_in_jupyter(source, shown):
    outputs = [_stream("printed\n"), {"output_type": "execute_result", "data": {"text/plain": "1"},
                                      "metadata": {}, "execution_count": 1}]
    kept = executed.displayed_outputs(source, outputs)
    assert kept[0] == _stream("printed\n")
    assert (len(kept) == 2) is shown
    with pytest.raises(ValueError, match="source"):
        executed.displayed_outputs(["x"], outputs)


def test_execute_notebooks_writes_copies_only_for_notebooks_that_ran(tmp_path):
    good, bad = tmp_path / "book" / "good.ipynb", tmp_path / "book" / "bad.ipynb"
    good.parent.mkdir()
    good.write_text(json.dumps(_notebook("import os\nprint(os.path.basename(os.getcwd()))", "2 * 21")))
    bad.write_text(json.dumps(_notebook("raise RuntimeError('boom')")))
    results = executed.execute_notebooks([good, bad], tmp_path / "out", root=tmp_path, jobs=2)
    assert results[str(good)] is None and "boom" in results[str(bad)]
    copy = json.loads((tmp_path / "out" / "book" / "good.ipynb").read_text())
    assert not (tmp_path / "out" / "book" / "bad.ipynb").exists()
    assert copy["cells"][0]["outputs"][0]["text"] == "book\n"        # run in the notebook's own folder
    assert copy["cells"][1]["outputs"][0]["data"]["text/plain"] == "42"
    out = tmp_path / "out" / "book"
    assert "boom" in (out / ("bad.ipynb" + executed.FAILED_SUFFIX)).read_text()   # the failure is marked
    assert not (out / ("good.ipynb" + executed.FAILED_SUFFIX)).exists()
    assert (tmp_path / "out" / executed.DONE_MARKER).is_file()                   # and the end of the run
    assert not list(tmp_path.rglob("*.partial"))
    assert executed.wait_for_copy(out / "good.ipynb", tmp_path / "out", 0) == "copy"
    assert executed.wait_for_copy(out / "bad.ipynb", tmp_path / "out", 0) == "failed"
    assert executed.wait_for_copy(out / "other.ipynb", tmp_path / "out", 0) == "finished"
    merged = executed.merge_outputs(json.loads(good.read_text()), copy)
    assert merged["cells"][1]["outputs"][0]["data"]["text/plain"] == "42"
    with pytest.raises(ValueError, match="jobs"):
        executed.execute_notebooks([good], tmp_path / "out", root=tmp_path, jobs=0)
    with pytest.raises(ValueError, match="ipynb"):
        executed.execute_notebooks([tmp_path / "x.txt"], tmp_path / "out", root=tmp_path)


def test_wait_for_copy_sees_a_copy_written_while_it_waits(tmp_path):
    """The book build started beside the executor waits for a chapter's copy, and gives up at its timeout."""
    import threading
    import time

    target = tmp_path / "chapters" / "ch.ipynb"
    start = time.monotonic()
    assert executed.wait_for_copy(target, tmp_path, 0.2, poll_s=0.05) == "timeout"
    assert time.monotonic() - start >= 0.2
    writer = threading.Timer(0.2, executed._write_atomically, (target, "{}"))
    writer.start()
    try:
        assert executed.wait_for_copy(target, tmp_path, 10, poll_s=0.05) == "copy"
    finally:
        writer.join()
    assert target.read_text() == "{}"
    for bad in (-1, float("nan"), "5"):
        with pytest.raises(ValueError, match="timeout_s"):
            executed.wait_for_copy(target, tmp_path, bad)
    with pytest.raises(ValueError, match="poll_s"):
        executed.wait_for_copy(target, tmp_path, 1, poll_s=0)
