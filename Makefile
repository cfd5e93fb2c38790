# The two commands of the README: `make app` and `make test`.
PYTHON ?= python3
VENV   ?= .venv
PY      = $(VENV)/bin/python
PORT   ?= 5006

.PHONY: app test bench chromium figures clean

$(VENV)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --upgrade pip
	$(PY) -m pip install -e '.[app,test]'
	touch $@

app: $(VENV)/.installed
	$(VENV)/bin/panel serve app/explorer.py --port $(PORT) --warm $(ARGS)

chromium:
	bash scripts/ensure-chromium.sh

test: $(VENV)/.installed chromium
	$(PY) -m ruff check .
	$(PY) -m pytest $(ARGS)

bench: $(VENV)/.installed
	$(PY) benchmarks/run.py $(ARGS)

figures: $(VENV)/.installed chromium
	$(PY) -m paper.figures --out artifacts/figures $(ARGS)

clean:
	rm -rf $(VENV) .pytest_cache .hypothesis build *.egg-info
