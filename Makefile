# The two commands of the README: `make demo` and `make test`.
SHELL := /bin/bash
JOBS ?= 2
RELEASE_DIR := build/release
DEBUG_DIR := build/debug
CMAKE_FLAGS ?=

.PHONY: deps demo test build-release build-debug test-release test-debug test-sanitize bench results doc fuzz clean

deps:
	@bash scripts/install_deps.sh

build-release: deps
	cmake -S . -B $(RELEASE_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(RELEASE_DIR) -j $(JOBS)

# The benchmarks are built in Release only: they measure, and Debug builds of them would only
# take time.
build-debug: deps
	cmake -S . -B $(DEBUG_DIR) -DCMAKE_BUILD_TYPE=Debug -DQUAD_DOMAINS_BUILD_BENCHMARKS=OFF $(CMAKE_FLAGS)
	cmake --build $(DEBUG_DIR) -j $(JOBS)

demo: build-release
	$(RELEASE_DIR)/src/quad_domains demo -o out/demo

test-release: build-release
	cd $(RELEASE_DIR) && ctest --output-on-failure -j $(JOBS)

# The remesh at two densities of the six largest shared meshes runs in Release only (the same
# code runs in Debug on the other shared and generated meshes): it repeats Release's run there.
LARGE_REMESH_TESTS := ValidAtTwoDensities/(bolt|bunny|fertility_fine|joint|rockerarm|sculpt)_
test-debug: build-debug
	cd $(DEBUG_DIR) && ctest --output-on-failure -j $(JOBS) -E '$(LARGE_REMESH_TESTS)'

test: test-release test-debug

# The test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (assertions on, as
# in Debug); any report fails the test that made it.
SANITIZE_DIR := build/sanitize
# The remesh at two densities of the six largest shared meshes (5k to 27k quads) takes 5 to 50
# minutes each under the sanitizers, and is left out as in Debug; so is the installed package's
# consumer, which checks packaging and is built and run in Release and Debug, and the examples,
# which run there too. At -O1, as the sanitizers advise: assertions stay on, the tests run
# faster, builds take as long.
SANITIZE_FLAGS := -O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
test-sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=Debug -DQUAD_DOMAINS_BUILD_BENCHMARKS=OFF -DQUAD_DOMAINS_BUILD_EXAMPLES=OFF \
	  -DCMAKE_CXX_FLAGS="$(SANITIZE_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="$(SANITIZE_FLAGS)" $(CMAKE_FLAGS)
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	cd $(SANITIZE_DIR) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) -E '$(LARGE_REMESH_TESTS)|install_and_consume'

# Prints every benchmark and writes the results tables of the documentation anew, measured on
# this machine.
bench: build-release
	$(RELEASE_DIR)/benchmark/Quad_domains/benchmark_extraction
	set -o pipefail; $(RELEASE_DIR)/benchmark/Quad_domains/benchmark_simplification | tee doc/Quad_domains/simplification_results.txt
	set -o pipefail; $(RELEASE_DIR)/benchmark/Quad_domains/benchmark_pipeline | tee doc/Quad_domains/pipeline_results.txt
	set -o pipefail; $(RELEASE_DIR)/benchmark/Quad_domains/benchmark_scale | tee doc/Quad_domains/scale_results.txt
	set -o pipefail; $(RELEASE_DIR)/benchmark/Quad_domains/benchmark_corpus | tee doc/Quad_domains/corpus_results.txt

results: bench

# The reference manual, build/doc/html/index.html; fails on any doxygen warning.
doc: deps
	cmake -DDOXYGEN=doxygen -DSOURCE_DIR=$(CURDIR) -DOUTPUT_DIR=$(CURDIR)/build/doc -P test/Quad_domains/documentation_test.cmake

# libFuzzer with AddressSanitizer and UndefinedBehaviorSanitizer over reading, checking, graph
# extraction and simplification (fuzz/Quad_domains/fuzz_pipeline.cpp), for FUZZ_SECONDS; the
# corpus grows in build/fuzz/corpus from the seeds, and any finding is written to build/fuzz/.
FUZZ_SECONDS ?= 300
fuzz:
	@bash scripts/install_deps.sh clang libclang-rt-14-dev
	mkdir -p build/fuzz/corpus
	clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
	  -Iinclude fuzz/Quad_domains/fuzz_pipeline.cpp -o build/fuzz/fuzz_pipeline -lgmp -lmpfr -pthread
	build/fuzz/fuzz_pipeline -max_total_time=$(FUZZ_SECONDS) -max_len=8192 -timeout=20 -rss_limit_mb=4096 \
	  -artifact_prefix=build/fuzz/ build/fuzz/corpus fuzz/Quad_domains/corpus

clean:
	rm -rf build out
