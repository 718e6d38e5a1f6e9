# rotlab: `make lab` opens the course, `make test` runs every test.
# Both create .venv on first use and keep it in step with pyproject.toml.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
# Two install stamps. A learner's `make lab` installs the course: the package and
# its runtime dependencies (pyproject.toml's `dependencies`), nothing else.
# `make test` (and the other developer targets) add the `test` and `grading` extras.
STAMP       := $(VENV)/.installed
TEST_STAMP  := $(VENV)/.installed-test

# How `make lab` starts JupyterLab: it serves the learner's own copy of the course, MY_COURSE
# (git-ignored), never the tracked notebooks: JupyterLab autosaves what it serves, and a later
# `git pull` would conflict with the learner's answers. On each `make lab`,
# `python -m rotlab.learner_copy` first makes the copy (notebooks/ and exercises/, which link to
# each other as ../exercises/... and back) or brings it up to date with the course without losing
# work (rotlab/learner_copy.py: one line per file updated, merged or kept), and signs what it
# wrote (`jupyter trust`, so the server does not warn "Notebook ... is not trusted").
# Notebook 1 opens first: it is JupyterLab's landing page (`LabApp.default_url`), the page the
# browser opens and the address the server prints. Where the webbrowser module finds no browser
# to start (a server, a container, ssh), JupyterLab would warn "No web browser found": there
# `make lab` starts it with --no-browser and says in a sentence to open that address instead.
# nbgrader's server extensions
# (installed by `make test`, for instructors) stay off here: a learner sees no nbgrader
# output. The kernels get CurveZMQ keys from the server (ipykernel declares support): without
# them every kernel warns "Kernel is running over TCP without encryption" in the terminal.
# Keep-alive pings are off: the kernels' websockets run on this machine, and with pings on,
# jupyter_server 2.21 asks tornado 6.6 for a ping timeout longer than the ping interval, which
# tornado refuses with a warning on the first kernel connection.
# The server saves each widget output as its "run this cell to see it" text
# (rotlab.learner_copy.pre_save_hook): autosaved with its widget views, a learner's notebook
# reopened as "Error displaying widget: model not found".
# tests/test_serve.py starts the server from these very lines (`make -n lab`).
MY_COURSE    ?= my-course
FIRST_PAGE   := /lab/tree/notebooks/01_keyframing.ipynb
# "yes" where no web browser can be started (evaluated only when the lab recipe runs).
HEADLESS      = $(shell $(PYTHON) -c 'import webbrowser; webbrowser.get()' >/dev/null 2>&1 || echo yes)
NBGRADER_OFF := $(foreach e,formgrader assignment_list course_list validate_assignment,--ServerApp.jpserver_extensions=nbgrader.server_extensions.$(e)=False)
LAB_ARGS     := --ServerApp.root_dir=$(MY_COURSE) $(NBGRADER_OFF) --MappingKernelManager.transport_encryption=auto \
                --ServerApp.websocket_ping_interval=0 --ContentsManager.pre_save_hook=rotlab.learner_copy.pre_save_hook \
                --LabApp.default_url=$(FIRST_PAGE)

.PHONY: lab test check venv clean notebooks exercises site

venv: $(STAMP)

# JupyterLab refuses to start as root without --allow-root (containers, CI machines).
ROOT_FLAG := $(if $(filter 0,$(shell id -u 2>/dev/null)),--allow-root,)

# The venv, with a current pip (both stamps start with it).
define NEW_VENV
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info >= (3, 10) else "rotlab needs Python 3.10 or newer; this is " + sys.version.split()[0] + " (set PYTHON=python3.x)")'
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --disable-pip-version-check --upgrade pip
endef

$(STAMP): pyproject.toml
	$(NEW_VENV)
	$(BIN)/python -m pip install --disable-pip-version-check -e .
	@touch $(STAMP)

# One install for `make test` on a fresh machine (the package is built once, with its
# extras); it leaves the course installed too, so a later `make lab` installs nothing.
$(TEST_STAMP): pyproject.toml
	$(NEW_VENV)
	$(BIN)/python -m pip install --disable-pip-version-check -e ".[test,grading,site]"
	$(BIN)/jupyter labextension disable --level=sys_prefix @jupyter/nbgrader  # learners see no nbgrader menus (README, "For instructors")
	@touch $(STAMP) $(TEST_STAMP) $(VENV)/.installed-site

# Bytecode for rotlab's own modules (skips what is current): where PYTHONDONTWRITEBYTECODE is
# set, Python would otherwise compile rotlab's source on every `import rotlab`
# (benchmarks/bench_import.py: 1.25x `import numpy` without bytecode, 1.02x with it).
COMPILE := $(BIN)/python -m compileall -q rotlab > /dev/null

# JupyterLab's defaults for this venv (a learner can still change them in Settings): no
# "Would you like to get notified about official Jupyter news?" toast over the first notebook.
LAB_OVERRIDES := $(VENV)/share/jupyter/lab/settings/overrides.json
$(LAB_OVERRIDES): tools/lab_overrides.json $(STAMP)
	@mkdir -p $(dir $@) && cp tools/lab_overrides.json $@

lab: $(STAMP) $(LAB_OVERRIDES)
	@$(COMPILE)
	@$(BIN)/python -m rotlab.learner_copy --course . --into $(MY_COURSE)
	@echo "Opening your copy of the course in JupyterLab: $(MY_COURSE)/notebooks/ (the lecture, notebook 1 first), $(MY_COURSE)/exercises/ (yours to work in). Ctrl-C stops it."
	@echo "To take a course update later: Ctrl-C, then git pull, then make lab (your answers are kept)."
	$(if $(HEADLESS),@echo "There is no web browser to start here: open notebook 1 in a browser of yours at the address JupyterLab prints below (it ends in $(FIRST_PAGE)?token=...).")
	@$(BIN)/jupyter lab $(ROOT_FLAG) $(LAB_ARGS) $(if $(HEADLESS),--no-browser)

# The course website's vendored front end (MathJax) and what its own widget manager is built
# from (site/build.mjs; the built site/js/widgets-site.js is committed), pinned by
# site/package-lock.json. `make test` installs it where npm is found (tests/test_site.py
# builds the site; without npm it skips, saying so).
NPM       := $(shell command -v npm 2>/dev/null)
SITE_NODE := site/node_modules/.package-lock.json
$(SITE_NODE): site/package.json site/package-lock.json
	cd site && npm ci --no-audit --no-fund
	@touch $(SITE_NODE)

# The scene's build tools and axe-core (js/package-lock.json): tests/test_scene_bundle.py rebuilds
# rotlab/static/scene.js from source, the browser tests inject axe-core. A learner's `make lab`
# needs neither: the bundle ships in the package.
JS_NODE := js/node_modules/.package-lock.json
$(JS_NODE): js/package.json js/package-lock.json
	cd js && npm ci --no-audit --no-fund
	@touch $(JS_NODE)

# What pytest runs beyond a bare `python -m pytest tests/test_x.py` (pyproject.toml keeps that fast:
# nbval off, no doctests): the docstrings' examples, and every notebook under strict nbval
# (never --nbval-lax for lecture or solution notebooks).
DOCTESTS := --doctest-modules
NBVAL    := -p nbval --nbval --nbval-current-env --nbval-sanitize-with tests/nbval_sanitize.cfg

# Everything: every tier, every notebook (tests/, rotlab/ doctests, notebooks/, solutions/).
# Three workers on two cores, each file on one (its module fixtures built once), the files in conftest.py's
# order (--no-loadscope-reorder keeps it; xdist would sort them by number of tests): a file that mostly waits
# (the nbgrader class, the hub) and one that keeps a core busy (the browser, the site) in turn, longest first.
# Measured on this 2-core machine (benchmarks/bench_test_cpu.py): two workers kept the cores 88 % busy, three
# 98 %, and the run took 995 s instead of 1,057 s.
test: $(TEST_STAMP) $(if $(NPM),$(SITE_NODE) $(JS_NODE),)
	@$(COMPILE)
	$(BIN)/python -m pytest -n 3 --dist loadfile --no-loadscope-reorder $(DOCTESTS) $(NBVAL)

# The inner loop, under a minute: the library, the exercises' checkers, the grader's verdict, the
# widgets' Python side, structure and doctests; no slow tier (the `slow` marker: nbval, browser,
# nbgrader, hub, site, network, kernel, build; see conftest.py). Run `make test` before you push.
check: $(TEST_STAMP)
	@$(COMPILE)
	$(BIN)/python -m pytest -n 2 -q $(DOCTESTS) -m "not slow" tests rotlab

# The course website, a folder of static files: build/site (serve it with any web server,
# e.g. `python3 -m http.server --bind 127.0.0.1 -d build/site`). No download at build time
# once site/node_modules is installed.
# It installs the course and the `site` extra only (Sphinx, myst-nb, the theme), not the test
# and grading tools; the first `npm ci` (site/node_modules) needs the npm registry.
SITE_STAMP := $(VENV)/.installed-site
$(SITE_STAMP): pyproject.toml
	$(NEW_VENV)
	$(BIN)/python -m pip install --disable-pip-version-check -e ".[site]"
	@touch $(STAMP) $(SITE_STAMP)

site: $(SITE_STAMP) $(SITE_NODE)
	$(BIN)/python tools/build_site.py build/site

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis build *.egg-info site/node_modules js/node_modules

# Re-execute the lecture and solution notebooks in place (after a change to rotlab).
notebooks: $(TEST_STAMP)
	$(BIN)/python tools/execute_notebooks.py

# Regenerate exercises/ from solutions/ (the single source).
exercises: $(TEST_STAMP)
	$(BIN)/python tools/make_exercises.py

.PHONY: exercise
# Step 1 of adding an exercise (README, "Adding an exercise"): its cells in the solution notebook, with
# nbgrader's metadata, and its record and checker stub in rotlab/exercises/nbNN_*.py:
#   make exercise NB=06 ID=unit-inverse [KIND=function ANSWER=unit_inverse LIBRARY=Quaternion.inv] [POINTS=1]
exercise: $(TEST_STAMP)
	@test -n "$(NB)" -a -n "$(ID)" || { echo "usage: make exercise NB=06 ID=unit-inverse [KIND=value|function] [ANSWER=name] [LIBRARY=Quaternion.inv] [POINTS=1]"; exit 2; }
	$(BIN)/python tools/new_exercise.py "$(NB)" "$(ID)" $(if $(KIND),--kind "$(KIND)",) $(if $(ANSWER),--answer "$(ANSWER)",) \
		$(if $(LIBRARY),--library "$(LIBRARY)",) $(if $(POINTS),--points "$(POINTS)",)

.PHONY: course
# Set up an nbgrader course folder in one step (README, "For instructors"):
#   make course DIR=path/to/course [EXCHANGE=path/to/exchange] [HINTS=all]
# It needs nbgrader: the `grading` extra, which the test stamp installs (and it turns nbgrader's menus off).
course: $(TEST_STAMP)
	@test -n "$(DIR)" || { echo "usage: make course DIR=path/to/course [EXCHANGE=path/to/exchange] [HINTS=all]"; exit 2; }
	$(BIN)/python tools/make_course.py "$(DIR)" $(if $(EXCHANGE),--exchange "$(EXCHANGE)",) $(if $(HINTS),--hints "$(HINTS)",)

.PHONY: hub
# A class hub on 127.0.0.1 to try (README, "For instructors"): demo learners rlstu01..., an instructor
# rlstuprof, their passwords printed; Ctrl-C stops it and removes those users again. Run as root; it needs
# npm (configurable-http-proxy) and PyPI on first use, and none of .venv (hub/rotlab_hub/deploy.py is
# standard library only and builds the users' own venv):   make hub [STUDENTS=3] [PORT=8000]
hub:
	PYTHONPATH=hub $(PYTHON) -m rotlab_hub try $(if $(STUDENTS),--students $(STUDENTS),) $(if $(PORT),--port $(PORT),)
