# The two commands of the README: `make demo` and `make test`.
SHELL := /bin/bash
JOBS ?= 2
RELEASE_DIR := build/release
DEBUG_DIR := build/debug
CMAKE_FLAGS ?=

.PHONY: deps demo test build-release build-debug test-release test-debug bench results doc clean

deps:
	@bash scripts/install_deps.sh

build-release: deps
	cmake -S . -B $(RELEASE_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(RELEASE_DIR) -j $(JOBS)

build-debug: deps
	cmake -S . -B $(DEBUG_DIR) -DCMAKE_BUILD_TYPE=Debug $(CMAKE_FLAGS)
	cmake --build $(DEBUG_DIR) -j $(JOBS)

demo: build-release
	$(RELEASE_DIR)/src/quad_domains demo -o out/demo

test-release: build-release
	cd $(RELEASE_DIR) && ctest --output-on-failure -j $(JOBS)

test-debug: build-debug
	cd $(DEBUG_DIR) && ctest --output-on-failure -j $(JOBS)

test: test-release test-debug

# Prints every benchmark and writes the results tables of the documentation anew, measured on
# this machine.
bench: build-release
	$(RELEASE_DIR)/benchmark/Quad_domains/benchmark_extraction
	set -o pipefail; $(RELEASE_DIR)/benchmark/Quad_domains/benchmark_simplification | tee doc/Quad_domains/simplification_results.txt
	set -o pipefail; $(RELEASE_DIR)/benchmark/Quad_domains/benchmark_pipeline | tee doc/Quad_domains/pipeline_results.txt

results: bench

# The reference manual, build/doc/html/index.html; fails on any doxygen warning.
doc: deps
	cmake -DDOXYGEN=doxygen -DSOURCE_DIR=$(CURDIR) -DOUTPUT_DIR=$(CURDIR)/build/doc -P test/Quad_domains/documentation_test.cmake

clean:
	rm -rf build out
