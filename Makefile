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

test: build
	ctest --preset release

bench: build
	build/bin/bench_host --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

clean:
	rm -rf build build-debug
