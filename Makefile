# Build, test and serve "The 3-PRP Planar Parallel Robot" book.
#
# The chapters are MyST Markdown notebooks, book/NN-*.md: the only source of
# each chapter. Notebooks (.ipynb) are build products, written under _build/.
# `make help` lists the targets: every target documented with a `## ` comment
# on its own line is listed, with that comment.

SHELL := /bin/bash
.DEFAULT_GOAL := book

PYTHON_BOOTSTRAP := $(shell command -v python3.11 2>/dev/null || command -v python3)
VENV      := .venv
BIN       := $(VENV)/bin
PY        := $(BIN)/python
PYTEST    := $(BIN)/pytest
JB        := $(BIN)/jupyter-book
STAMP     := $(VENV)/.installed
# JupyterLab settings shipped with the project (open a chapter .md as a notebook)
LAB_OVERRIDES     := tools/jupyterlab/overrides.json
LAB_OVERRIDES_DST := $(VENV)/share/jupyter/lab/settings/overrides.json
VENDOR    := _build/vendor
MATHJAX   := $(VENDOR)/mathjax
MJ_STAMP  := $(MATHJAX)/.vendored
MJ_SRC    := node_modules/mathjax
HTML      := _build/html
NOTEBOOKS := _build/notebooks
# each edition's chapters executed once, by nbval (tools/nbval_capture.py keeps its outputs), reused by
# the HTML and PDF builds: tools.execute writes the edition and checks it, then nbval runs every notebook
# whose key changed, one per pytest-xdist worker (CHECK_JOBS), and the plugin writes it executed.
EXECUTED  := _build/executed
NBVAL_RUN = $(PYTEST) -c pytest.ini -p tools.nbval_capture -p no:cacheprovider -q -n $(CHECK_JOBS) --dist loadfile \
            --nbval-lax --nbval-current-env
# nbval runs only when a notebook is to execute (its workers' start costs half a minute under load)
EXECUTE_READER  = n=$$($(PY) -m tools.execute reader --count --out $(EXECUTED)/reader) && \
                  if [ "$$n" = 0 ]; then echo "nbval: nothing to execute"; else \
                  $(NBVAL_RUN) --executed-out $(EXECUTED)/reader $(EXECUTED)/reader-notebooks; fi
EXECUTE_STUDENT = n=$$(PRP3_SEED="$(SEED)" $(PY) -m tools.execute student --count --seed "$(SEED)" --out $(EXECUTED)/student) && \
                  if [ "$$n" = 0 ]; then echo "nbval: nothing to execute"; else \
                  PRP3_SEED="$(SEED)" $(NBVAL_RUN) --nbval-run-skipped --executed-out $(EXECUTED)/student \
                  $(EXECUTED)/student-notebooks; fi
STUDENT   ?= _build/student
STUDENT_SRC := _build/student-src
KIT       := _build/student-kit.zip
COURSE    ?= _build/course
ANSWERS   ?= _build/answers
PAGES     := _build/pages
PDF       := _build/pdf
READER_PDF  := $(PDF)/prp3-book.pdf
STUDENT_PDF := $(PDF)/prp3-book-student.pdf
# SEED=N: the exercises' own numbers of seed N (student, course, answers); empty: the book's numbers
SEED      ?=
LAB_PORT  ?= 8888
EXPLORE_DIR  ?= _build/explore
EXPLORE_PORT ?= 0
EXPLORE_NB   := 11-explorer.md

.PHONY: all help setup venv vendor book notebooks student student-notebooks course course-setup answers pages release \
        pdf student-pdf \
        test check unit nbval test-student test-coursework test-pdf \
        browser browser-lab browser-explorer browser-stress lab explore bench bench-explorer clean distclean

## The same as book (the default target).
all: book

## List the targets with their descriptions.
help:
	@awk '/^## /{desc=(desc ? desc " " : "") substr($$0,4); next} \
	  /^[a-zA-Z][a-zA-Z0-9_-]*:/ && desc {split($$0,t,":"); printf "  make %-17s %s\n", t[1], desc} \
	  {if ($$0 !~ /^## /) desc=""}' $(firstword $(MAKEFILE_LIST))

# ---------------------------------------------------------------- set-up
## Create the virtual environment and vendor MathJax (every other target runs it).
setup: venv vendor

## Create .venv and install the pinned requirements and prp3lib (editable).
venv: $(STAMP) $(LAB_OVERRIDES_DST)

$(STAMP): requirements.txt pyproject.toml
	@if [ ! -x "$(PY)" ]; then \
	  echo "Creating $(VENV) with $(PYTHON_BOOTSTRAP)"; \
	  "$(PYTHON_BOOTSTRAP)" -m venv $(VENV); \
	fi
	$(PY) -m pip install --disable-pip-version-check -q -r requirements.txt
	@touch $(STAMP)

# JupyterLab reads overrides.json from the environment's app settings folder.
$(LAB_OVERRIDES_DST): $(LAB_OVERRIDES) $(STAMP)
	mkdir -p $(dir $@)
	cp $(LAB_OVERRIDES) $@

## Copy MathJax 3 from npm into _build/vendor (served by Sphinx as _static/).
vendor: $(MJ_STAMP)

node_modules/.package-lock.json: package.json package-lock.json
	npm ci --no-audit --no-fund
	@touch $@

$(MJ_STAMP): node_modules/.package-lock.json
	rm -rf $(MATHJAX)
	mkdir -p $(MATHJAX)/es5/input/tex $(MATHJAX)/es5/output
	cp $(MJ_SRC)/LICENSE $(MJ_SRC)/package.json $(MATHJAX)/
	cp $(MJ_SRC)/es5/tex-mml-chtml.js $(MATHJAX)/es5/
	cp -R $(MJ_SRC)/es5/input/tex/extensions $(MATHJAX)/es5/input/tex/
	cp -R $(MJ_SRC)/es5/input/mml $(MATHJAX)/es5/input/
	cp -R $(MJ_SRC)/es5/output/chtml $(MATHJAX)/es5/output/
	cp -R $(MJ_SRC)/es5/a11y $(MJ_SRC)/es5/ui $(MJ_SRC)/es5/sre $(MATHJAX)/es5/
	@touch $@

# ---------------------------------------------------------------- book and editions
# Each chapter is executed once, by nbval (the reader edition, one notebook per worker;
# again only when the chapter, prp3lib or requirements.txt changed), and the build shows those
# outputs (PRP3_EXECUTED: book/_ext/prp3_course.py). Without PRP3_EXECUTED, _config.yml's
# execute_notebooks: force executes every chapter in the build. --all (fresh Sphinx environment)
# and an emptied _build/html: every page is re-read, every warning re-reported, and no stale
# page of a removed chapter survives.
## Build the HTML book (reader edition) with -W -n; every chapter executed (once: make nbval's run).
book: setup
	$(EXECUTE_READER)
	rm -rf $(HTML)
	PRP3_EXECUTED=$(abspath $(EXECUTED)/reader) $(JB) build . -W -n --keep-going --all
	@echo "Start page: $(abspath $(HTML)/index.html)"

## Write the .ipynb of every chapter, without outputs: _build/notebooks (reader) and _build/student.
notebooks: setup
	$(PY) -m tools.editions reader --clean --out $(NOTEBOOKS) --seed "$(SEED)"
	$(PY) -m tools.editions student --clean --out $(STUDENT) --seed "$(SEED)"

## Write only the student notebooks into _build/student (SEED=N: numbers of seed N).
student-notebooks: setup
	$(PY) -m tools.editions student --clean --out $(STUDENT) --seed "$(SEED)"

# The student site is a second Jupyter Book, written from the same chapters into
# _build/student-src (tools/student_site.py) and built there.
# The kit (its answer hashes: a minute of one core) is written beside the execution and the site build.
## Student edition (SEED=N: numbers of seed N): notebooks and HTML site in _build/student, and _build/student-kit.zip.
student: student-notebooks
	$(PY) -m tools.student_site --out $(STUDENT_SRC) --seed "$(SEED)"
	$(PY) -m tools.kit --out $(KIT) --seed "$(SEED)" & kit=$$!; \
	{ $(EXECUTE_STUDENT) && \
	  PRP3_SEED="$(SEED)" PRP3_EXECUTED=$(abspath $(EXECUTED)/student) $(JB) build $(STUDENT_SRC) -W -n --keep-going --all; }; \
	site=$$?; wait $$kit; kit=$$?; \
	if [ $$kit != 0 ]; then echo "error: the student kit (tools.kit) failed, exit $$kit" >&2; fi; \
	[ $$site = 0 ] && [ $$kit = 0 ]
	rm -rf $(STUDENT)/html && cp -R $(STUDENT_SRC)/_build/html $(STUDENT)/html
	@echo "Student site: $(abspath $(STUDENT)/html/index.html)"
	@echo "Student kit:  $(abspath $(KIT))"

# The grading kernel runs as the user KERNEL_USER (created by course-setup; root needed).
KERNEL_USER ?= prp3-kernel
## nbgrader course directory in _build/course (SEED=N, ROSTER=csv, CHAPTERS=book/NN-x.md ...) with its grading kernel; see book/instructors.md.
course: setup
	$(PY) -m tools.course --out $(COURSE) --seed "$(SEED)" --roster "$(ROSTER)" $(CHAPTERS)
	$(MAKE) --no-print-directory course-setup

## The course's grading kernel (as root): user KERNEL_USER, kernel/env with the student kit, permissions, boundary check.
course-setup: setup
	$(PY) -m tools.course_setup --course $(COURSE) --user $(KERNEL_USER)

# The student notebooks' first cell installs RELEASE_WHEEL from the GitHub release v$(VERSION)
# (tools/bookconfig.py release_source): attach it to that release.
VERSION   = $(shell sed -n 's/^version = "\(.*\)"/\1/p' pyproject.toml)
RELEASE   := _build/release
RELEASE_WHEEL = $(RELEASE)/prp3lib-$(VERSION)-py3-none-any.whl
## The release's assets in _build/release: the student kit and its wheel (attach both to the GitHub release vVERSION).
release: student
	rm -rf $(RELEASE) && mkdir -p $(RELEASE)
	cp $(KIT) $(RELEASE)/prp3-student-kit-$(VERSION).zip
	$(PY) -c 'import sys, zipfile; z = zipfile.ZipFile(sys.argv[1]); n = [x for x in z.namelist() if x.endswith(".whl")]; open(sys.argv[2], "wb").write(z.read(n[0]))' $(KIT) $(RELEASE_WHEEL)
	@echo "Release v$(VERSION): attach $(abspath $(RELEASE))/* to the GitHub release v$(VERSION)"

## Answer sheets (HTML + JSON) in _build/answers, instructors only: STUDENT=id, or ROSTER=file.csv (header id),
## or the book's numbers; the course secret from COURSE=dir (default _build/course), SECRET= or SECRET_FILE=.
answers: setup
	$(PY) -m tools.answers --out $(ANSWERS) --seed "$(SEED)" --student "$(if $(filter _build/student,$(STUDENT)),,$(STUDENT))" --roster "$(ROSTER)" \
	  --secret "$(SECRET)" --secret-file "$(SECRET_FILE)" --course "$(COURSE)"

# The PDF editions print the single-page HTML build (tools/pdf.py) with Debian's Chromium.
# That build shares the Sphinx environment of the HTML build of the same book (_build/.doctrees,
# _build/student-src/_build/.doctrees): after `make book` / `make student` no chapter is executed
# again (without them, the chapters are executed once here).
## The reader's book as one PDF (A4, outline, solutions printed open): _build/pdf/prp3-book.pdf.
pdf: setup
	$(EXECUTE_READER)
	PRP3_EXECUTED=$(abspath $(EXECUTED)/reader) $(PY) -m tools.pdf --book . --out $(READER_PDF)

## The student edition as one PDF (no solutions): _build/pdf/prp3-book-student.pdf.
student-pdf: setup $(STUDENT_SRC)/_config.yml
	$(EXECUTE_STUDENT)
	PRP3_SEED="$(SEED)" PRP3_EXECUTED=$(abspath $(EXECUTED)/student) $(PY) -m tools.pdf --book $(STUDENT_SRC) --out $(STUDENT_PDF)

# the student site's sources, rewritten only when a source of theirs is newer (`make student` writes them too)
$(STUDENT_SRC)/_config.yml: $(wildcard book/*.md book/*.bib) _config.yml _toc.yml tools/student_site.py tools/editions.py
	$(PY) -m tools.student_site --out $(STUDENT_SRC) --seed "$(SEED)"

## Assemble the published site in _build/pages: the reader site, the student site under student/.
pages:
	@test -f $(HTML)/index.html || { echo "run make book first"; exit 1; }
	@test -f $(STUDENT)/html/index.html || { echo "run make student first"; exit 1; }
	rm -rf $(PAGES) && cp -R $(HTML) $(PAGES) && cp -R $(STUDENT)/html $(PAGES)/student
	touch $(PAGES)/.nojekyll
	@echo "Publish with: $(BIN)/ghp-import -n -p -f -b gh-pages $(PAGES)"

# ---------------------------------------------------------------- tests
# `make test` is a graph of stages run side by side (make -j TEST_JOBS -k -O), each as soon as what it
# reads exists: the unit tests, each edition executed once by nbval, then each edition's site (the
# student one with its kit), then the coursework tests, the browser tests and the PDFs. Each stage's
# output is printed whole when it ends (-O); every stage runs even when another failed (-k), and a
# failed stage fails `make test`. The two stages off the longest paths (the unit tests and the JupyterLab
# test) run at a lower priority (nice), so that they fill the cores' idle time first.
# _build/test-stages/NAME keeps each stage's start, end and exit status; the table is printed last.
TEST_JOBS ?= 4
STAGES    := _build/test-stages
TEST_STAGES := stage-nbval-student stage-nbval stage-unit stage-lab stage-book stage-student \
               stage-coursework stage-browser stage-pdf stage-student-pdf stage-test-pdf
# $(call stage,NAME,COMMAND): run COMMAND as the stage NAME, keeping its times and exit status
stage = @mkdir -p $(STAGES); s=$$(date +%s.%N); $(2); rc=$$?; \
        echo "$$s $$(date +%s.%N) $$rc" > $(STAGES)/$(1); exit $$rc
SUBMAKE = $(MAKE) --no-print-directory
FILLER  = nice -n 10
## Everything CI runs, side by side: unit tests, each edition executed once, both sites, the kit, nbgrader, the browser tests, both PDFs.
test: setup
	@rm -rf $(STAGES); mkdir -p $(STAGES); date +%s.%N > $(STAGES)/.start
	@$(SUBMAKE) -k -O -j$(TEST_JOBS) $(TEST_STAGES); rc=$$?; \
	$(PY) -m tools.stages $(STAGES) $(TEST_STAGES); exit $$rc

.PHONY: $(TEST_STAGES)
# The stages (each also runs alone, after the stages it needs: `make stage-browser` builds the book first).
## Stage of make test: the unit tests and doctests (make unit), at a lower priority.
stage-unit:                                ; $(call stage,unit,$(FILLER) $(SUBMAKE) unit)
## Stage of make test: the reader edition executed by nbval (make nbval).
stage-nbval:                               ; $(call stage,nbval,$(SUBMAKE) nbval)
## Stage of make test: the student edition executed by nbval (make test-student).
stage-nbval-student:                       ; $(call stage,nbval-student,$(SUBMAKE) test-student)
## Stage of make test: the live widgets in JupyterLab (make browser-lab), at a lower priority.
stage-lab:                                 ; $(call stage,lab,$(FILLER) $(SUBMAKE) browser-lab)
## Stage of make test: the HTML book from nbval's outputs (make book), after stage-nbval.
stage-book: stage-nbval                    ; $(call stage,book,$(SUBMAKE) book)
## Stage of make test: the student site and kit (make student), after stage-nbval-student.
stage-student: stage-nbval-student         ; $(call stage,student,$(SUBMAKE) student)
## Stage of make test: the coursework tests (as make test-coursework), after stage-student.
stage-coursework: stage-student            ; $(call stage,coursework,$(COURSEWORK_TESTS))
## Stage of make test: the browser tests of the built book (make browser), after stage-book.
stage-browser: stage-book                  ; $(call stage,browser,$(SUBMAKE) browser)
## Stage of make test: the reader's PDF (make pdf), after stage-book.
stage-pdf: stage-book                      ; $(call stage,pdf,$(SUBMAKE) pdf)
## Stage of make test: the student edition's PDF (make student-pdf), after stage-student.
stage-student-pdf: stage-student           ; $(call stage,student-pdf,$(SUBMAKE) student-pdf)
## Stage of make test: the checks of both PDFs (as make test-pdf), after stage-pdf and stage-student-pdf.
stage-test-pdf: stage-pdf stage-student-pdf; $(call stage,test-pdf,$(PDF_TESTS))

# The loop to run before every commit: what `make unit` runs minus the tests marked slow
# (pytest.ini), on CHECK_JOBS workers (pytest-xdist; auto: one per core). `--dist worksteal`: a
# worker that runs out of tests takes half of another's queue, so a long test started late does
# not leave the other workers idle at the end.
CHECK_JOBS ?= auto
UNIT_RUN = $(PYTEST) -n $(CHECK_JOBS) --dist worksteal --doctest-modules src/prp3lib tests
## Before every commit (about a minute, on 2 cores): unit tests and doctests in parallel, without the slow, browser and coursework tests.
check: setup
	$(UNIT_RUN) -q -m "not browser and not coursework and not pdf and not slow"

## Unit tests and the doctests of prp3lib, the slow ones included.
unit: setup
	$(UNIT_RUN) -m "not browser and not coursework and not pdf"

# nbval --nbval-lax runs every notebook of the edition, one per worker: a cell that raises fails it;
# the plugin tools/nbval_capture.py keeps the outputs of every notebook that passed, for the builds.
## nbval: execute every chapter of the reader edition (a failing cell fails it); the book shows these outputs.
nbval: setup
	$(EXECUTE_READER)

# nbval runs every cell (--nbval-run-skipped), the answer placeholders and their checks (tag nbval-skip) too, as the
# student site shows them; a chapter whose later cells use a variable set only in a removed
# solution cell fails here, and one that reads a name only the nbval-skip cells bind too.
## Write the student edition and execute every chapter of it (once: the student site shows these outputs).
test-student: student-notebooks
	$(EXECUTE_STUDENT)

# test_student_site.py searches _build/student and the kit for every reference answer;
# test_student_kit.py installs the kit in a fresh python3.11 venv (minutes: pip's cache
# helps); test_nbgrader.py is the round trip and test_grading.py the cheats (both as root: the
# grading kernel runs as the user prp3-kernel-test); test_launch.py builds a small site.
# On every core (CHECK_JOBS); the tests of the one nbgrader course keep to one worker (tests/conftest.py).
COURSEWORK_TESTS = $(PYTEST) -v -p no:cacheprovider -n $(CHECK_JOBS) --dist loadgroup -m coursework tests/
## Build the student edition, then its leak search, the kit in a fresh venv, nbgrader and its cheats, launch links.
test-coursework: student
	$(COURSEWORK_TESTS)

PDF_TESTS = $(PYTEST) -v -p no:cacheprovider -m pdf tests/test_pdf.py
# The two editions side by side (each print keeps about one core busy, with pauses on its server).
## Build both PDFs, then check them (tests/test_pdf.py): pages, outline, math, chapters, links, solutions.
test-pdf: setup
	$(MAKE) --no-print-directory -j2 -O pdf student-pdf
	$(PDF_TESTS)

# Each pytest-xdist worker (CHECK_JOBS: one per core) serves the book and drives a Chromium of its own;
# the tests of one page (one class) keep to one worker (loadscope), which opens the page once for them.
## Browser test of the built book (needs `make book` first).
browser: setup
	$(PYTEST) -v -n $(CHECK_JOBS) --dist loadscope -m browser tests/test_browser.py

## Every live widget of the book in JupyterLab (headless Chromium): sliders moved, figures checked, saves.
browser-lab: setup
	$(PYTEST) -v -p no:cacheprovider -m browser tests/test_lab_browser.py

## The same as browser-lab (its former name).
browser-explorer: browser-lab

# Not part of `make test`: shows that the browser tests wait for states, not for fixed times.
## Browser tests of the built book three times in a row beside a parallel unit run (needs `make book`).
browser-stress: setup
	tools/stress_browser.sh

# ---------------------------------------------------------------- JupyterLab
# A fresh random token each time; --allow-root only when run as root (CI, sandboxes).
# The chapters (.md) open as notebooks (tools/jupyterlab/overrides.json), and
# saving writes the .md back, without outputs.
## JupyterLab on 127.0.0.1 in book/; chapters open as notebooks.
lab: setup
	@token=$$($(PY) -c 'import secrets; print(secrets.token_hex(16))'); \
	echo "JupyterLab (root: book/, Ctrl-C to stop):"; \
	echo "    http://127.0.0.1:$(LAB_PORT)/lab?token=$$token"; \
	cd book && exec ../$(BIN)/jupyter lab --ip=127.0.0.1 --port=$(LAB_PORT) \
	  --no-browser --ServerApp.port_retries=0 --IdentityProvider.token="$$token" \
	  $(if $(filter 0,$(shell id -u)),--allow-root)

# EXPLORE_PORT=0 picks a free port. Same server flags as tests/test_lab_browser.py:
# no news, no update check, no PyPI extension manager, settings/workspaces under _build/explore.
## JupyterLab on 127.0.0.1 with the explorer chapter; prints its address.
explore: setup
	@port=$(EXPLORE_PORT); \
	if [ "$$port" = 0 ]; then \
	  port=$$($(PY) -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'); \
	fi; \
	token=$$($(PY) -c 'import secrets; print(secrets.token_hex(16))'); \
	settings=$(EXPLORE_DIR)/settings/@jupyterlab/apputils-extension; \
	mkdir -p "$$settings" $(EXPLORE_DIR)/workspaces; \
	printf '{"fetchNews": "false", "checkForUpdates": false}\n' > "$$settings/notification.jupyterlab-settings"; \
	echo "The explorer (chapter 11) in JupyterLab, root book/ (Ctrl-C to stop). Open:"; \
	echo "    http://127.0.0.1:$$port/lab/tree/$(EXPLORE_NB)?token=$$token"; \
	echo "then Run > Run All Cells. Saving writes book/$(EXPLORE_NB) back, without outputs."; \
	exec $(BIN)/jupyter lab --no-browser --ServerApp.ip=127.0.0.1 --ServerApp.port=$$port \
	  --ServerApp.port_retries=0 --IdentityProvider.token="$$token" --ServerApp.root_dir="$(CURDIR)/book" \
	  --LabApp.news_url=None --LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate \
	  --LabApp.extension_manager=readonly \
	  --LabApp.user_settings_dir="$(CURDIR)/$(EXPLORE_DIR)/settings" \
	  --LabApp.workspaces_dir="$(CURDIR)/$(EXPLORE_DIR)/workspaces" \
	  $(if $(filter 0,$(shell id -u)),--allow-root)

# ---------------------------------------------------------------- benchmarks
## Time inverse_dynamics (samples/s, memory per sample) at several N.
bench: setup
	$(PY) benchmarks/bench_inverse_dynamics.py

## Time the explorer's update (median and p90, ms).
bench-explorer: setup
	$(PY) benchmarks/bench_explorer.py

# ---------------------------------------------------------------- misc
## Remove build products (keeps .venv and node_modules).
clean:
	rm -rf _build .pytest_cache
	find . -path ./.venv -prune -o -path ./node_modules -prune -o \
	  \( -name __pycache__ -o -name .ipynb_checkpoints \) -type d -print0 | xargs -0 rm -rf

## Remove build products, .venv and node_modules.
distclean: clean
	rm -rf $(VENV) node_modules
