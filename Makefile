# Thin wrapper around the setup script and the CMake presets; the real build is CMake.
PRESET ?= default
BUILD  := build/$(PRESET)
JOBS   ?= $(shell nproc)

.PHONY: all setup configure build run test bench asan clean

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

test: build
	@ctest --preset $(PRESET) -j $(JOBS)

bench: build
	@cmake --build --preset $(PRESET) --target bench

asan:
	@$(MAKE) --no-print-directory test PRESET=asan

clean:
	rm -rf build
