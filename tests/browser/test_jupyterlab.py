"""The kernel explorers work for real: JupyterLab, started headless as `make lab` does, runs a chapter and a
slider moved with the keyboard redraws the explorer's figure.

The chapters are copied to a temporary folder first, so that JupyterLab's autosave never writes outputs into
the committed notebooks. Skips (locally) or fails (``REQUIRE_BROWSER=1``) without Chromium.
"""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import pytest

from conftest import ROOT, unavailable

CHAPTERS = ROOT / "chapters"
RUN_TIMEOUT_MS = 600_000  # a whole chapter runs in the kernel (a minute or two on a loaded 2-core machine)


def _kernel_explorer_chapter() -> Path | None:
    """A chapter with a kernel explorer: one that calls ``explorer.interactive()`` (chapter 3 preferred),
    else one that shows an older ``*_explorer(...)`` widget."""
    found = []
    for path in sorted(CHAPTERS.glob("[0-9][0-9]_*.ipynb")):
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        code = ["".join(c["source"]) for c in cells if c["cell_type"] == "code"]
        rank = 0 if any(".interactive()" in s for s in code) else 1 if any("_explorer(" in s for s in code) else None
        if rank is not None:
            found.append((rank, not path.name.startswith("03_"), path))
    return min(found)[2] if found else None


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class _Server:
    """A JupyterLab server, started headless as `make lab` does, on a copy of the chapters (in a temporary
    folder, removed by :meth:`stop`)."""

    def __init__(self, chapter: Path):
        self.chapter = chapter
        self.folder = Path(tempfile.mkdtemp(prefix="sl-lab-"))
        work = self.folder / "chapters"
        shutil.copytree(CHAPTERS, work, ignore=shutil.ignore_patterns("_checks", ".ipynb_checkpoints"))
        self.port, self.token = _free_port(), "sl-test-" + os.urandom(6).hex()
        args = [str(Path(sys.executable).parent / "jupyter"), "lab", str(work), "--no-browser", f"--port={self.port}",
                "--ServerApp.ip=127.0.0.1", f"--IdentityProvider.token={self.token}", "--ServerApp.open_browser=False"]
        if os.geteuid() == 0:
            args.append("--allow-root")  # as `make lab` does when run as root (CI, containers)
        env = dict(os.environ, JUPYTER_CONFIG_DIR=str(self.folder / "config"),
                   JUPYTER_RUNTIME_DIR=str(self.folder / "runtime"),
                   JUPYTERLAB_WORKSPACES_DIR=str(self.folder / "workspaces"),
                   # this test moves the kernel explorer; the static explorer's frames are the book's (the page
                   # checks move them), so the chapter's run here renders only its first frame
                   SUSPENSION_LIB_EXPLORER_FRAMES="initial")
        self.log_path = self.folder / "lab.log"
        self.log = open(self.log_path, "w")
        self.process = subprocess.Popen(args, stdout=self.log, stderr=subprocess.STDOUT, env=env, cwd=work)
        self.base = f"http://127.0.0.1:{self.port}"

    def wait_ready(self, timeout: float = 120) -> None:
        deadline = time.time() + timeout
        while True:
            try:
                with urllib.request.urlopen(f"{self.base}/api/status?token={self.token}", timeout=5) as r:
                    if r.status == 200:
                        return
            except OSError:
                pass
            if self.process.poll() is not None or time.time() > deadline:
                self.log.flush()
                pytest.fail("JupyterLab did not start: " + self.log_path.read_text()[-2000:])
            time.sleep(0.2)

    def stop(self) -> None:
        self.process.terminate()
        try:
            self.process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.process.kill()
        self.log.close()
        shutil.rmtree(self.folder, ignore_errors=True)


_early: list[_Server] = []


def start_early() -> None:
    """Start the server as soon as the session's tests are known (``conftest.pytest_collection_finish``), so
    that its start-up (some 10 s on a loaded 2-core machine) overlaps the page checks run before this test."""
    chapter = _kernel_explorer_chapter()
    if chapter is not None and not _early:
        _early.append(_Server(chapter))


def stop_early() -> None:
    while _early:
        _early.pop().stop()


@pytest.fixture
def lab():
    """A JupyterLab server on a copy of the chapters: (base url, token, notebook name)."""
    if _early:
        server = _early.pop()
    else:
        chapter = _kernel_explorer_chapter()
        if chapter is None:
            pytest.skip("no chapter has a kernel explorer")
        server = _Server(chapter)
    try:
        server.wait_ready()
        yield server.base, server.token, server.chapter.name
    finally:
        server.stop()


DIALOG = ".jp-Dialog .jp-mod-accept"
HANDLE = ".jp-OutputArea-output .widget-slider .noUi-handle"


def _wait_accepting_kernel_dialog(page, condition: str, timeout: float = 180_000):
    """Wait until ``condition`` (a JS predicate) holds; JupyterLab may ask meanwhile which kernel to start:
    take the proposed one (the venv's Python 3). Polls instead of waiting a fixed time for a dialog."""
    check = "(dialog) => !!document.querySelector(dialog) || (%s)()" % condition
    deadline = time.time() + timeout / 1000
    while True:
        page.wait_for_function(check, arg=DIALOG, timeout=max(1.0, deadline - time.time()) * 1000)
        if page.evaluate("(dialog) => !!document.querySelector(dialog)", DIALOG):
            page.locator(DIALOG).first.click(timeout=10_000)
            page.wait_for_function("(dialog) => !document.querySelector(dialog)", arg=DIALOG, timeout=10_000)
            continue
        return


def test_kernel_explorer_redraws_in_jupyterlab(chromium, lab):
    base, token, name = lab
    context = chromium.new_context(viewport={"width": 1400, "height": 1000})
    page = context.new_page()
    try:
        page.goto(f"{base}/lab/tree/{name}?token={token}", wait_until="domcontentloaded", timeout=120_000)
        page.wait_for_selector(".jp-Notebook .jp-Cell", timeout=120_000)
        # the kernel is up when the status bar says so; "Run All Cells" before that can be lost
        _wait_accepting_kernel_dialog(page, "() => { const bar = document.querySelector('#jp-main-statusbar');"
                                            " return !!bar && /Idle/.test(bar.innerText); }")
        page.locator(".lm-MenuBar-item", has_text="Run").first.click()
        page.get_by_role("menuitem", name="Run All Cells", exact=True).click()
        _wait_accepting_kernel_dialog(page, f"() => !!document.querySelector({HANDLE!r})", timeout=RUN_TIMEOUT_MS)
        handle = page.locator(HANDLE).first
        handle.wait_for(state="attached", timeout=RUN_TIMEOUT_MS)
        output = handle.locator("xpath=ancestor::div[contains(@class, 'jp-OutputArea-output')][1]")
        image = output.locator("img").first
        image.wait_for(state="attached", timeout=60_000)
        page.wait_for_function("img => img.complete && img.naturalWidth > 0", arg=image.element_handle(),
                               timeout=120_000)
        before = image.get_attribute("src")
        handle.scroll_into_view_if_needed()
        handle.focus()
        handle.press("ArrowRight")
        page.wait_for_function("([img, before]) => img.getAttribute('src') !== before && img.naturalWidth > 0",
                               arg=[image.element_handle(), before], timeout=180_000)
        errors = page.locator(".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr']").count()
        tracebacks = page.locator(".jp-OutputArea-output .ansi-red-fg, .jp-RenderedText[data-mime-type*=error]").count()
        assert tracebacks == 0, f"{name}: a cell failed in JupyterLab ({errors} stderr outputs)"
    finally:
        context.close()
