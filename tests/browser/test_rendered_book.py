"""The rendered HTML book, checked in a real headless browser (Debian's Chromium).

Run after the book is built (``make test`` does: unit tests, notebooks, book build, then this). Every page
must load with no failed request and no request leaving the machine, its images must load, its math must be
typeset by the MathJax served from the book itself, and no cell may show an error.

Locally the checks skip, with a message, when no Chromium is installed or the book is not built; CI sets
``REQUIRE_BROWSER=1`` so that a missing browser or book fails instead.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HTML = ROOT / "_build" / "html"
SKIP_NAMES = {"genindex.html", "search.html", "py-modindex.html"}
REDIRECT = "index.html"  # the book's entry point only redirects to book/intro.html
REQUIRED = os.environ.get("REQUIRE_BROWSER") == "1"


def _unavailable(reason: str):
    if REQUIRED:
        pytest.fail(reason + " (REQUIRE_BROWSER=1)")
    pytest.skip(reason)


def _chromium() -> str | None:
    return os.environ.get("CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")


def _pages() -> list[Path]:
    if not HTML.exists():
        return []
    return sorted(p for p in HTML.rglob("*.html")
                  if p.name not in SKIP_NAMES and p.relative_to(HTML).as_posix() != REDIRECT and not {"_static", "_sources", "_images"} & set(p.parts))


@pytest.fixture(scope="module")
def browser():
    if not (HTML / "index.html").exists():
        _unavailable(f"the book is not built ({HTML / 'index.html'} missing): run `make book` first")
    executable = _chromium()
    if executable is None:
        _unavailable("no Chromium installed (Debian: apt-get install chromium); browser check skipped")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=executable, headless=True, args=[
            "--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
            "--disable-sync", "--no-first-run", "--disable-quic"])
        yield b
        b.close()


def test_book_has_pages():
    if not HTML.exists():
        _unavailable("the book is not built: run `make book` first")
    names = {p.relative_to(HTML).as_posix() for p in _pages()}
    assert "book/intro.html" in (HTML / REDIRECT).read_text(), "index.html must lead to the introduction"
    for required in ("book/intro.html", "book/scorecard.html", "chapters/01_passive_quarter_car.html"):
        assert required in names, f"{required} missing from the built book"


INSPECT = """async () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) { await MathJax.startup.promise; }
  const images = Array.from(document.images).filter(i => !i.closest('.headerlink'));
  await Promise.all(images.map(i => i.complete ? null : new Promise(r => { i.onload = r; i.onerror = r; })));
  const broken = images.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.getAttribute('src'));
  const body = document.querySelector('article') || document.body;
  return {
    images: images.length,
    broken: broken,
    math: body.querySelectorAll('span.math, div.math').length,
    typeset: body.querySelectorAll('mjx-container').length,
    mathjaxSrc: Array.from(document.scripts).map(s => s.src).filter(s => /mathjax/i.test(s)),
    tracebacks: body.querySelectorAll('.output.traceback, .cell_output .traceback').length,
    errorText: /Traceback \\(most recent call last\\)|\\w+Error: /.test(
        Array.from(body.querySelectorAll('.cell_output')).map(e => e.innerText).join('\\n')),
  };
}"""


@pytest.mark.parametrize("page_path", _pages(), ids=lambda p: p.relative_to(HTML).as_posix())
def test_page_renders(browser, page_path: Path):
    context = browser.new_context()  # a fresh context per page: no state carried between pages
    page = context.new_page()
    failed, external = [], []
    page.on("requestfailed", lambda r: failed.append(r.url))
    page.on("request", lambda r: external.append(r.url) if r.url.startswith(("http:", "https:")) else None)
    page.goto(page_path.as_uri(), wait_until="load")
    info = page.evaluate(INSPECT)  # waits for MathJax and for every image to load or fail
    context.close()
    assert not failed, f"requests failed: {failed}"
    assert not external, f"the page reaches for the network (the book must work offline): {external}"
    assert not info["broken"], f"images that did not load: {info['broken']}"
    if info["math"]:
        assert info["mathjaxSrc"] and all(s.startswith("file:") for s in info["mathjaxSrc"]), \
            f"MathJax must come from the book itself, got {info['mathjaxSrc']}"
        assert info["typeset"] >= info["math"], f"{info['math']} math elements but {info['typeset']} typeset"
    assert info["tracebacks"] == 0 and not info["errorText"], "a cell output shows an error"
    if page_path.parent.name == "chapters":
        assert info["images"] >= 1, "a chapter page with no figure: its plots did not render"


def test_scorecard_lists_chapter_checks():
    page = HTML / "book" / "scorecard.html"
    if not page.exists():
        _unavailable("the book is not built: run `make book` first")
    text = page.read_text()
    assert "Chapter 1: the passive quarter car" in text
    assert text.count("<tr") >= 20, "the scorecard table has fewer rows than chapter 1 has checks"
    assert "REPRODUCED" in text
