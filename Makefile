# Thin wrapper: dependencies, build, quickstart, tests. CMake presets do the real work.
.PHONY: all deps build run test bench clean

all: build

deps:
	scripts/install-deps.sh

build: deps
	cmake --preset release
	cmake --build --preset release

run: build
	build/bin/vnhost run configs/quickstart.yaml --overwrite
	@echo "next: the same recipe over 3 seeds in both worlds (a few minutes):"
	@echo "  build/bin/vnhost sweep configs/sweeps/learnable_features.yaml"
	@echo "and on the camera's RGB and depth through the paper's network (docs/results.md):"
	@echo "  build/bin/vnhost sweep configs/sweeps/learnable_neighborhood.yaml"

test: build
	ctest --preset release

# Every benchmark program, medians of 5 repetitions.
bench: build
	for b in build/bin/bench_*; do $$b --benchmark_repetitions=5 --benchmark_report_aggregates_only=true; done

clean:
	rm -rf build build-debug
