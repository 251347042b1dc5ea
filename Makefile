# Thin wrapper around the setup script and the CMake presets; the real build is CMake.
PRESET ?= default
BUILD  := build/$(PRESET)
JOBS   ?= $(shell nproc)

.PHONY: all setup configure build sanitize-build run test bench asan fuzz memcheck package install clean

all: build

setup:
	@./setup.sh

configure: setup
	@cmake --preset $(PRESET) >/dev/null

build: configure
	@cmake --build --preset $(PRESET) -j $(JOBS)

# Opens the modeler on the sample hairstyle when it exists and a display is there;
# otherwise renders the sample to a PNG with the CLI and prints its path.
run: build
	@$(BUILD)/run-sample.sh

# The default tree's ctest includes sanitize.suite, the tests of the sanitizer tree (preset
# asan, docs/reliability.md): its part for them is built here, with the build's output in view.
test: build sanitize-build
	@ctest --preset $(PRESET) -j $(JOBS)

sanitize-build: setup
ifeq ($(PRESET),default)
	@cmake --preset asan >/dev/null
	@cmake --build --preset sanitize -j $(JOBS)
endif

# A .deb of the build (docs/install.md): build/$(PRESET)/package/tuft_<version>_amd64.deb.
package: build
	@cmake --build --preset $(PRESET) --target package

# Installs the build, stripped, under PREFIX (default /usr/local; DESTDIR is honoured too).
PREFIX ?= /usr/local
install: build
	@cmake --install $(BUILD) --prefix $(PREFIX) --strip

bench: build
	@cmake --build --preset $(PRESET) --target bench

asan:
	@$(MAKE) --no-print-directory test PRESET=asan

# Fuzzes each loader for FUZZ_SECONDS (docs/reliability.md, "Fuzzing").
FUZZ_SECONDS ?= 300
fuzz: setup
	@cmake --preset fuzz -DTUFT_FUZZ_SECONDS=$(FUZZ_SECONDS) >/dev/null
	@cmake --build --preset fuzz -j $(JOBS)
	@ctest --preset fuzz -R '^fuzz\.run\.' -j $(JOBS)

# Every CLI command on every sample under valgrind's memcheck (docs/reliability.md).
memcheck: configure
	@cmake --build --preset default --target tuft -j $(JOBS)
	@ctest --preset memcheck -j $(JOBS)

clean:
	rm -rf build
