# Two commands on a fresh machine: `make run` (the service) and `make test` (the suite).
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp

.PHONY: install run worker test bench clean

$(STAMP): pyproject.toml
	@$(PYTHON) -c 'import sys; sys.exit(0 if sys.version_info >= (3, 11) else "cogito needs Python >= 3.11")'
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[dev]'
	@touch $(STAMP)

install: $(STAMP)

run: install  ## migrate SQLite, serve API + job consumer on 127.0.0.1:8000
	$(BIN)/cogito serve

worker: install
	$(BIN)/cogito worker

test: install  ## the whole suite (PostgreSQL/Redis parts run when COGITO_TEST_*_URL are set)
	$(BIN)/python -m pytest -q

bench: install
	$(BIN)/cogito bench api
	$(BIN)/cogito bench import
	$(BIN)/cogito bench projection
	$(BIN)/cogito bench probcog

clean:
	rm -rf $(VENV) var/cogito.db* var/cogito-queue.db*
