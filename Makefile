# rotlab: `make lab` opens the course, `make test` runs every test.
# Both create .venv on first use and keep it in step with pyproject.toml.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: lab test venv clean

venv: $(STAMP)

# JupyterLab refuses to start as root without --allow-root (containers, CI machines).
ROOT_FLAG := $(if $(filter 0,$(shell id -u 2>/dev/null)),--allow-root,)

$(STAMP): pyproject.toml
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info >= (3, 10) else "rotlab needs Python 3.10 or newer; this is " + sys.version.split()[0] + " (set PYTHON=python3.x)")'
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --upgrade pip
	$(BIN)/python -m pip install -e ".[test,grading]"
	$(BIN)/jupyter labextension disable --level=sys_prefix @jupyter/nbgrader  # learners see no nbgrader menus (README, "For instructors")
	@touch $(STAMP)

lab: $(STAMP)
	$(BIN)/jupyter lab $(ROOT_FLAG) notebooks/

test: $(STAMP)
	$(BIN)/python -m pytest

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis build *.egg-info

.PHONY: notebooks exercises
# Re-execute the lecture and solution notebooks in place (after a change to rotlab).
notebooks: $(STAMP)
	$(BIN)/python tools/execute_notebooks.py

# Regenerate exercises/ from solutions/ (the single source).
exercises: $(STAMP)
	$(BIN)/python tools/make_exercises.py

.PHONY: course
# Set up an nbgrader course folder in one step (README, "For instructors"):
#   make course DIR=path/to/course [EXCHANGE=path/to/exchange]
course: $(STAMP)
	@test -n "$(DIR)" || { echo "usage: make course DIR=path/to/course [EXCHANGE=path/to/exchange]"; exit 2; }
	$(BIN)/python tools/make_course.py "$(DIR)" $(if $(EXCHANGE),--exchange "$(EXCHANGE)",)
