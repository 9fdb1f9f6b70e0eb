# Two commands do all the set-up on a fresh machine:
#   make book   -> .venv (created if missing), installs, builds _build/html with every notebook executed
#   make test   -> pytest on tests/, nbval on every chapter, the strict book build, the browser check
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
BUILD_FLAGS := -W -n --keep-going

.PHONY: help install book test unit notebooks book-strict browser lab bench clean exercises exercise-sheets pdf unit-then-notebooks

help:
	@echo "make book    build the book into _build/html (creates $(VENV) when missing)"
	@echo "make test    unit tests, notebook tests, strict book build, browser check"
	@echo "make pdf     the whole book as one PDF, _build/pdf/book.pdf (reuses the executed notebooks of make book)"
	@echo "make lab     JupyterLab on the chapters, widgets working"
	@echo "make bench   speed benchmarks (bench/)"
	@echo "make exercises  student copies of the chapters (solutions removed) in _build/exercises"
	@echo "make clean   remove _build and the check records"

$(STAMP): requirements.txt pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.txt
	$(BIN)/python -m pip install --quiet --no-deps -e .
	touch $(STAMP)

install: $(STAMP)

book: $(STAMP)
	$(BIN)/jupyter-book build . $(BUILD_FLAGS)
	@echo "Book: $(CURDIR)/_build/html/index.html"

unit: $(STAMP)
	$(BIN)/python -m pytest tests --ignore=tests/browser -q

# Every chapter executed once, two at a time (pytest-xdist; loadscope keeps a notebook on one worker).
# The static explorers render only their first frame here (SUSPENSION_LIB_EXPLORER_FRAMES=initial): nobody
# reads nbval's output, and in `make test` the strict book build renders every frame (failing on any error)
# and the browser checks move every slider of the built book.
NBVAL_WORKERS ?= 2
notebooks: $(STAMP)
	SUSPENSION_LIB_EXPLORER_FRAMES=initial $(BIN)/python -m pytest -n $(NBVAL_WORKERS) --dist loadscope --nbval-lax --nbval-current-env chapters -q

book-strict: $(STAMP)
	rm -rf _build/html _build/.doctrees
	$(BIN)/jupyter-book build . $(BUILD_FLAGS)

# The rendered book in headless Chromium (tests/browser): every page at 1280 and 390 px, the static
# explorers moved, and JupyterLab running a chapter and moving a kernel explorer.
browser: $(STAMP)
	$(BIN)/python -m pytest tests/browser -q -rs

# The whole book as one PDF: a single-page build (it reuses the notebooks executed by `make book`, from
# _build/.doctrees) printed by headless Chromium after MathJax has typeset; also copied into the HTML book,
# whose landing page links to it.
pdf: $(STAMP)
	$(BIN)/jupyter-book build . --builder singlehtml -n --keep-going
	$(BIN)/python book/_ext/print_pdf.py _build/singlehtml/book/intro.html _build/pdf/book.pdf
	mkdir -p _build/html && cp _build/pdf/book.pdf _build/html/book.pdf

# The strict book build executes the notebooks on one core; the unit and notebook tests run beside it on the
# other (each notebook is executed once by each). Then the browser checks read the built book, beside the
# exercise sheets (which need no book).
test: $(STAMP)
	$(MAKE) --no-print-directory -j2 book-strict unit-then-notebooks
	$(MAKE) --no-print-directory -j2 browser exercise-sheets

unit-then-notebooks: unit
	$(MAKE) --no-print-directory notebooks NBVAL_WORKERS=1

lab: $(STAMP)
	$(BIN)/jupyter lab chapters $(if $(filter 0,$(shell id -u)),--allow-root,)

bench: $(STAMP)
	$(BIN)/python bench/bench_frequency_response.py
	$(BIN)/python bench/bench_rms_response.py
	$(BIN)/python bench/bench_full_car_control.py
	$(BIN)/python bench/bench_quarter_car_simulate.py
	$(BIN)/python bench/bench_preview.py

clean:
	rm -rf _build chapters/_checks

# The exercise sheets under nbval: per chapter, the student copy's exercise cells run with the answers left
# empty (every check says "not answered yet") and then with the reference answers (every check passes).
exercise-sheets: $(STAMP)
	rm -rf _build/exercise-tests
	$(BIN)/python tools/make_exercises.py --out _build/exercises --tests _build/exercise-tests
	$(BIN)/python -m pytest --nbval-lax --nbval-current-env -p no:cacheprovider _build/exercise-tests -q

# Student copies of every chapter (solution cells removed, check cells kept) in _build/exercises/.
exercises: $(STAMP)
	$(BIN)/python tools/make_exercises.py --out _build/exercises
