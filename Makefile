# Thin wrapper: dependencies, build, quickstart, tests. CMake presets do the real work.
.PHONY: all deps build run test sanitize bench clean

all: build

deps:
	scripts/install-deps.sh

build: deps
	cmake --preset release
	cmake --build --preset release

run: build
	build/bin/vnhost run configs/quickstart.yaml --overwrite
	@echo "next, the results of docs/results.md: the same recipe over 5 seeds in both worlds (minutes),"
	@echo "  build/bin/vnhost sweep configs/sweeps/learnable_features.yaml"
	@echo "and on the camera's RGB and depth, 3 seeds a world (10-14 minutes a run, two at a time):"
	@echo "  build/bin/vnhost sweep configs/sweeps/learnable_neighborhood.yaml"
	@echo "  build/bin/vnhost sweep configs/sweeps/learnable_city.yaml"

test: build
	ctest --preset release
	$(MAKE) sanitize

# The unit, plugin, conformance and fuzz tests again, built with ASan + UBSan (the
# sanitize preset; the e2e tests are left to the release build, CMakePresets.json says why).
sanitize: deps
	cmake --preset sanitize
	cmake --build --preset sanitize
	ctest --preset sanitize

# Every benchmark program, medians of 5 repetitions.
bench: build
	for b in build/bin/bench_*; do $$b --benchmark_repetitions=5 --benchmark_report_aggregates_only=true; done

clean:
	rm -rf build build-sanitize
