# rockphoto — developer tasks.  Everything runs with the venv's python
# (.venv, made from Debian's /usr/bin/python3 with --system-site-packages, so
# that PyQGIS, numpy, scipy and opencv come from Debian).
SHELL := /bin/bash

PLUGIN    := rockphoto_plugin
VENV      := .venv
PY        := $(VENV)/bin/python
SYS_PY    := /usr/bin/python3
STAMP     := $(VENV)/.requirements-dev.stamp
# which checkout (and pyproject.toml) is installed in .venv
INSTALL_STAMP := $(VENV)/.rockphoto-install.stamp
VERSION   := $(shell sed -n 's/^version[[:space:]]*=[[:space:]]*//p' metadata.txt)
DIST_ZIP  := dist/$(PLUGIN)-$(VERSION).zip
BUILD_DIR := build/package

# libopenblas0-pthread: without it Debian's NumPy/SciPy use the reference BLAS
# (a 1000² matrix product 22× slower here; the ROMA adjustment 1.4× slower)
DEB_PACKAGES := qgis python3-qgis python3-numpy python3-scipy python3-opencv \
                python3-pyproj python3-venv poppler-utils fonts-noto-cjk \
                pyqt5-dev-tools qttools5-dev-tools python3-matplotlib xvfb xauth \
                libopenblas0-pthread python3-setuptools python3-wheel python3-gdal \
                postgresql-15 postgresql-15-postgis-3 python3-psycopg2

# Qt 5 tools (the /usr/bin wrappers go through qtchooser)
LRELEASE  := $(firstword $(wildcard /usr/lib/qt5/bin/lrelease) lrelease)
PYLUPDATE := pylupdate5
TS_FILES  := $(wildcard i18n/*.ts)
QM_FILES  := $(TS_FILES:.ts=.qm)
# sources scanned for translatable strings (self.tr / translate, and the engine's
# QT_TRANSLATE_NOOP("EngineMessages", ...) message templates)
I18N_SOURCES := $(PLUGIN)/plugin.py $(wildcard $(PLUGIN)/processing/*.py) \
                $(wildcard $(PLUGIN)/gui/*.py) $(wildcard $(PLUGIN)/report/*.py) \
                $(wildcard $(PLUGIN)/core/*.py) $(wildcard $(PLUGIN)/core/*/*.py) \
                $(wildcard $(PLUGIN)/app/*.py) $(wildcard $(PLUGIN)/commands/*.py) \
                $(PLUGIN)/cli.py

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

export QT_QPA_PLATFORM ?= offscreen

.PHONY: setup system-deps install-cli translations test demo bench package plugin-folder \
        dev-install lint i18n-update clean \
        screenshots map

## setup: Debian packages (only the missing ones), .venv, pinned dev deps, this checkout
## installed in .venv (the `rockphoto` command), .qm files
setup: system-deps $(STAMP) install-cli translations

system-deps:
	@missing=""; \
	for p in $(DEB_PACKAGES); do \
	  [ "$$(dpkg-query -W -f='$${db:Status-Status}' $$p 2>/dev/null)" = installed ] \
	    || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "setup: installing Debian packages:$$missing"; \
	  $(SUDO) apt-get update && \
	  DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y $$missing; \
	else \
	  echo "setup: Debian packages present"; \
	fi

$(PY): | system-deps
	$(SYS_PY) -m venv --system-site-packages $(VENV)

$(STAMP): requirements-dev.txt | $(PY)
	$(PY) -m pip install --disable-pip-version-check -q -r requirements-dev.txt
	touch $@

## install-cli: this checkout installed into .venv in editable mode (pyproject.toml), which
## gives the `rockphoto` command; redone only when pyproject.toml or the checkout's place
## changes.  --no-deps: NumPy, SciPy, OpenCV and pyproj stay Debian's;
## --no-build-isolation: Debian's setuptools and wheel build it, nothing is downloaded
install-cli: $(STAMP)
	@want="$(CURDIR) $$(cksum < pyproject.toml)"; \
	if [ "$$(cat $(INSTALL_STAMP) 2>/dev/null)" = "$$want" ]; then \
	  echo "setup: rockphoto command installed"; \
	else \
	  $(PY) -m pip install --disable-pip-version-check -q --no-deps --no-build-isolation -e . \
	    && echo "$$want" > $(INSTALL_STAMP) && echo "setup: installed the rockphoto command"; \
	fi

translations: $(QM_FILES)

i18n/%.qm: i18n/%.ts | system-deps
	QT_SELECT=5 $(LRELEASE) -silent $< -qm $@

## i18n-update: refresh the .ts files from the sources (keeps existing translations)
i18n-update: | system-deps
	QT_SELECT=5 $(PYLUPDATE) -noobsolete $(I18N_SOURCES) -ts $(TS_FILES)

## test: engine tests without QGIS, then QGIS tests (pytest exit 5 = no tests is fine)
test: setup
	@rc_core=0; rc_qgis=0; \
	$(PY) -m pytest -p no:qgis -p no:pytest-qt tests/core || rc_core=$$?; \
	[ $$rc_core -eq 5 ] && rc_core=0; \
	$(PY) -m pytest tests/qgis || rc_qgis=$$?; \
	[ $$rc_qgis -eq 5 ] && rc_qgis=0; \
	echo "make test: tests/core exit $$rc_core, tests/qgis exit $$rc_qgis"; \
	[ $$rc_core -eq 0 ] && [ $$rc_qgis -eq 0 ]

demo: setup
	$(PY) -m $(PLUGIN).demo

## map: export the simulated slope and render its plan and face views to build/map_*.png
map: setup
	$(PY) tools/render_map.py

bench: setup
	$(PY) bench/run_bench.py --scipy-cap 120

## screenshots: PNGs of the results panel, photo view and map on a demo site
## (build/screenshots/), in a real QGIS GUI under Xvfb; then the whole QGIS main window
## at 1366x768 after each step of the workflow, in English and Japanese (window_*.png)
screenshots: setup translations
	QT_QPA_PLATFORM=xcb xvfb-run -a -s "-screen 0 1600x1200x24" $(PY) tools/screenshots.py
	$(PY) tools/screenshots.py --window en
	$(PY) tools/screenshots.py --window ja

## plugin-folder: the installable plugin assembled in build/package/rockphoto_plugin from
## the code (rockphoto_plugin/), metadata.txt, resources/, the compiled i18n/*.qm, LICENSE
plugin-folder: translations
	@test -n "$(VERSION)" || { echo "package: no version in metadata.txt"; exit 1; }
	rm -rf $(BUILD_DIR)
	mkdir -p $(BUILD_DIR)/$(PLUGIN)/i18n
	tar -C . --exclude='__pycache__' --exclude='*.py[cod]' \
	    --exclude='tests' --exclude='test_*.py' --exclude='.*' \
	    -cf - $(PLUGIN) resources | tar -C $(BUILD_DIR) -xf -
	mv $(BUILD_DIR)/resources $(BUILD_DIR)/$(PLUGIN)/resources
	cp metadata.txt LICENSE $(BUILD_DIR)/$(PLUGIN)/
	cp $(QM_FILES) $(BUILD_DIR)/$(PLUGIN)/i18n/
	@for f in metadata.txt __init__.py LICENSE resources/icon.png; do \
	  test -f $(BUILD_DIR)/$(PLUGIN)/$$f || { echo "package: missing $$f"; exit 1; }; \
	done
	@ls $(BUILD_DIR)/$(PLUGIN)/i18n/*.qm >/dev/null 2>&1 || { echo "package: no .qm"; exit 1; }

## package: dist/rockphoto_plugin-<version>.zip with one top folder rockphoto_plugin/
package: plugin-folder
	rm -f $(DIST_ZIP)
	mkdir -p dist
	cd $(BUILD_DIR) && $(SYS_PY) -m zipfile -c $(CURDIR)/$(DIST_ZIP) $(PLUGIN)
	@echo "package: $(DIST_ZIP)"

## dev-install: link the source tree into a QGIS profile as an installed plugin would
## look (PROFILE=default; QGIS_PROFILES to override the profiles folder); edits are live
QGIS_PROFILES ?= $(HOME)/.local/share/QGIS/QGIS3/profiles
PROFILE ?= default
DEV_DIR := $(QGIS_PROFILES)/$(PROFILE)/python/plugins/$(PLUGIN)
dev-install: translations
	rm -rf "$(DEV_DIR)"
	mkdir -p "$(DEV_DIR)/i18n"
	for f in $(CURDIR)/$(PLUGIN)/*; do ln -s "$$f" "$(DEV_DIR)/"; done
	ln -s $(CURDIR)/resources $(CURDIR)/metadata.txt $(CURDIR)/LICENSE "$(DEV_DIR)/"
	for f in $(QM_FILES); do ln -s "$(CURDIR)/$$f" "$(DEV_DIR)/i18n/"; done
	@echo "dev-install: $(DEV_DIR) (enable RockPhoto in QGIS's plugin manager)"

lint: $(STAMP)
	$(PY) -m ruff check $(PLUGIN) tests bench tools

clean:
	rm -rf build dist .pytest_cache .ruff_cache .hypothesis .qgis-settings bench/out
	rm -f $(QM_FILES)
	find . -path ./$(VENV) -prune -o -name __pycache__ -type d -prune -exec rm -rf {} +
