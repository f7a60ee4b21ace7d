# sgrl top-level entry points. `make demo` and `make test` each do the whole set-up
# on a fresh Debian machine: install missing packages, configure, build, run.
BUILD_DIR    ?= build
SANITIZE_DIR ?= build-sanitize
CLANG_DIR    ?= build-clang
JOBS         ?= $(shell nproc)
WERROR       ?= ON
CMAKE_FLAGS  ?=

.PHONY: all deps configure build demo samples sample-building sample-dynamic sample-crowd sample-dungeon test test-sanitize test-clang format format-check tidy bench clean

all: build

deps:
	@bash tools/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSGRL_WERROR=$(WERROR) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# The main job: import the bundled office tilemap, build its distance map and alert
# areas, and render them (paper Figure 3 a-c) to build/demo/office.png.
demo: build
	@bash tools/demo.sh $(BUILD_DIR)

# The sample scenes of samples/ (they read ../shared/maps, or SGRL_MAPS): each writes its
# JSON report and picture under $(BUILD_DIR)/samples and prints its figures.
sample-building: build
	@bash samples/building/run.sh $(BUILD_DIR)
sample-dynamic: build
	@bash samples/dynamic/run.sh $(BUILD_DIR)
sample-crowd: build
	@bash samples/crowd/run.sh $(BUILD_DIR)
sample-dungeon: build
	@bash samples/dungeon/run.sh $(BUILD_DIR)
samples: sample-building sample-dynamic sample-crowd sample-dungeon

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

test-sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=Debug -DSGRL_SANITIZE=ON -DSGRL_WERROR=$(WERROR) $(CMAKE_FLAGS)
	cmake --build $(SANITIZE_DIR) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(SANITIZE_DIR) --output-on-failure -j $(JOBS) -LE "bench|sample|web"

# The second compiler: the whole suite built with clang (warnings as errors), in $(CLANG_DIR).
test-clang: deps
	CC=clang CXX=clang++ cmake -S . -B $(CLANG_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSGRL_WERROR=$(WERROR) \
	  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON $(CMAKE_FLAGS)
	cmake --build $(CLANG_DIR) -j $(JOBS)
	ctest --test-dir $(CLANG_DIR) --output-on-failure -j $(JOBS) -LE "bench|embed|sample|web"

# House style (.clang-format): `make format` rewrites the sources, `make format-check` fails on any difference.
SOURCES = git ls-files '*.c' '*.cpp' '*.h'
format: deps
	$(SOURCES) | xargs clang-format -i
format-check: deps
	$(SOURCES) | xargs clang-format --dry-run --Werror

# The checks of .clang-tidy over the shipped code (runtime, plugin) and the editor tools,
# with the compile commands of the clang build (run after test-clang, which makes them).
tidy: deps
	@bash tools/tidy.sh $(CLANG_DIR) $(JOBS)

bench: build
	@for b in $(BUILD_DIR)/bin/bench_*; do echo "== $$b"; $$b; done

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(CLANG_DIR)
