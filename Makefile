# sarnwalk: the two commands a new user needs are `make run` and `make test`.
# Both install missing Debian packages, configure and build first.
BUILD ?= build
JOBS  ?= $(shell nproc 2>/dev/null || echo 2)
OUT   ?= runs
CMAKE_FLAGS ?=
VENV  ?= .venv

.PHONY: all deps configure build python-path run test test-cluster bench fuzz format clean

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)
	@$(MAKE) --no-print-directory python-path

# `import sarnwalk` in the venv: the package the build just made ($(BUILD)/python, with links to
# python/sarnwalk), put on the venv's path by a .pth file (docs/python.md)
python-path:
	@site=$$($(VENV)/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])') && \
	  echo "$(abspath $(BUILD))/python" > "$$site/sarnwalk-build.pth" && \
	  echo "python: import sarnwalk in $(VENV) loads $(abspath $(BUILD))/python/sarnwalk"

# The main job: the reproduction report of every figure (README.md); prints where the report is.
run: build
	$(BUILD)/sarnwalk reproduce --out $(OUT)/report

# Builds and runs the whole test suite; prints CTest's summary; non-zero on any failure.
test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600

# The Slurm job array on a real one-node Slurm on this machine (tests/cluster/run_cluster_test.sh,
# docs/cluster.md): installs slurm-wlm and munge if missing; under a minute.
test-cluster: build
	bash tests/cluster/run_cluster_test.sh $(BUILD)

bench: build
	cmake --build $(BUILD) -j $(JOBS) --target benchmarks
	@for b in $(BUILD)/*_bench; do echo "== $$b"; $$b --benchmark_counters_tabular=true || exit 1; done

# libFuzzer targets (clang) in build-fuzz/, each run for 60 s; non-zero on any finding (README).
fuzz: deps
	bash scripts/fuzz.sh 60

format:
	@find src tests bench -name '*.h' -o -name '*.cc' | xargs clang-format -i
	@echo "formatted"

clean:
	rm -rf $(BUILD)
