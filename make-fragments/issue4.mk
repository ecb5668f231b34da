# Targets of the explorer (chapter 11) and of the student edition.
# Included by the Makefile (`include make-fragments/issue4.mk`); uses its
# variables PY, PYTEST, BIN and its `setup` target.
#
#   make student           student edition of book/*.ipynb in _build/student (solutions removed)
#   make test-student      build it, then run it under nbval (every chapter must still run)
#   make explore           JupyterLab on 127.0.0.1 with book/11-explorer.ipynb; prints the address
#   make browser-explorer  real-browser test of the explorer (JupyterLab + headless Chromium)
#   make bench-explorer    time the explorer's update (median and p90, ms)

STUDENT      ?= _build/student
EXPLORE_DIR  ?= _build/explore
EXPLORE_PORT ?= 0
EXPLORE_NB   := 11-explorer.ipynb

.PHONY: student test-student explore browser-explorer bench-explorer

student: setup
	$(PY) tools/make_student.py --clean --book book --out $(STUDENT)

# nbval skips the answer/check cells (tag nbval-skip); a chapter whose later
# cells use a variable set only in a removed solution cell fails here.
test-student: student
	$(PYTEST) -p no:cacheprovider --nbval-lax --nbval-current-env $(STUDENT)/

# EXPLORE_PORT=0 picks a free port. Same server flags as tests/test_explorer_browser.py:
# no news, no update check, no PyPI extension manager, settings/workspaces under _build/explore.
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
	echo "then Run > Run All Cells. Outputs are saved into book/$(EXPLORE_NB): run 'make strip' before committing."; \
	exec $(BIN)/jupyter lab --no-browser --ServerApp.ip=127.0.0.1 --ServerApp.port=$$port \
	  --ServerApp.port_retries=0 --IdentityProvider.token="$$token" --ServerApp.root_dir="$(CURDIR)/book" \
	  --LabApp.news_url=None --LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate \
	  --LabApp.extension_manager=readonly \
	  --LabApp.user_settings_dir="$(CURDIR)/$(EXPLORE_DIR)/settings" \
	  --LabApp.workspaces_dir="$(CURDIR)/$(EXPLORE_DIR)/workspaces" \
	  $(if $(filter 0,$(shell id -u)),--allow-root)

# Starts its own JupyterLab on a temporary copy of the chapter; screenshots in _build/screenshots/.
browser-explorer: setup
	$(PYTEST) -v -p no:cacheprovider -m browser tests/test_explorer_browser.py

bench-explorer: setup
	$(PY) benchmarks/bench_explorer.py
