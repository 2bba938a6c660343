# FVSS: thin wrapper over CMake and ctest. `make demo` runs the main job, `make test` the tests.
BUILD      ?= build
SAN_BUILD  ?= build-sanitize
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
JOBS       ?= $(shell nproc)
CMAKE_ARGS ?=
MAKEFLAGS  += --no-print-directory

# Every Debian package the project needs to build, test, run the demo and plot.
DEBIAN_PACKAGES := \
  build-essential cmake pkg-config ccache git \
  libgdal-dev gdal-bin libcgal-dev libeigen3-dev libmeshoptimizer-dev libassimp-dev \
  libopenscenegraph-dev openscenegraph \
  libgtest-dev libgmock-dev libbenchmark-dev \
  nlohmann-json3-dev libcli11-dev libpng-dev zlib1g-dev libzstd-dev libssl-dev \
  xvfb xauth libgl1-mesa-dri fonts-dejavu-core \
  ferret-datasets gnuplot-nox

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: all deps build test bench sanitize fuzz demo clean

all: build

# Idempotent: one dpkg-query when everything is present; apt-get only for what is missing.
deps:
	@installed=$$(dpkg-query -W -f='$${db:Status-Status} $${Package}\n' $(DEBIAN_PACKAGES) 2>/dev/null \
	    | awk '$$1 == "installed" { print $$2 }'); \
	missing=""; \
	for p in $(DEBIAN_PACKAGES); do echo "$$installed" | grep -qx "$$p" || missing="$$missing $$p"; done; \
	if [ -z "$$missing" ]; then echo "make deps: all $(words $(DEBIAN_PACKAGES)) packages present"; exit 0; fi; \
	echo "make deps: installing$$missing"; \
	$(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get update -q && \
	$(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -q $$missing

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS)

build: $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

test: deps
	$(MAKE) build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# Benchmarks run one at a time so they do not compete for the cores they measure.
bench: build
	cmake --build $(BUILD) --target bench -j 1

sanitize: deps
	cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFVSS_SANITIZE=ON $(CMAKE_ARGS)
	cmake --build $(SAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=0:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(SAN_BUILD) --output-on-failure -j $(JOBS)

# libFuzzer with ASan/UBSan (clang), one fuzzer per decoder, FUZZ_SECONDS each; the corpora grow
# under $(FUZZ_BUILD)/fuzz-corpus. A finding stops the run non-zero and leaves the input as
# $(FUZZ_BUILD)/crash-*; replay it with `$(FUZZ_BUILD)/tests/fuzz/fuzz_tile FILE`.
FUZZERS := fuzz_tile fuzz_manifest
fuzz: deps
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
	  -DCMAKE_CXX_COMPILER=clang++ -DFVSS_FUZZ=ON $(CMAKE_ARGS)
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fvss_fuzz_seeds $(FUZZERS)
	$(FUZZ_BUILD)/tests/fuzz/fvss_fuzz_seeds $(FUZZ_BUILD)/fuzz-corpus
	@for f in $(FUZZERS); do \
	  name=$${f#fuzz_}; log=$(FUZZ_BUILD)/$$f.log; mkdir -p $(FUZZ_BUILD)/fuzz-corpus/$$name-work; \
	  echo "make fuzz: $$f for $(FUZZ_SECONDS) s"; \
	  $(FUZZ_BUILD)/tests/fuzz/$$f -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 \
	    -artifact_prefix=$(FUZZ_BUILD)/ $(FUZZ_BUILD)/fuzz-corpus/$$name-work \
	    $(FUZZ_BUILD)/fuzz-corpus/$$name-seeds > $$log 2>&1; status=$$?; \
	  grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)' $$log; \
	  if [ $$status != 0 ]; then tail -n 40 $$log; echo "make fuzz: $$f found a defect (see $$log)"; exit 1; fi; \
	done

demo: deps
	$(MAKE) build
	@echo "make demo: the Shenyang flight is not built yet (issues 4 and 5 add it)"

clean:
	rm -rf $(BUILD) $(SAN_BUILD) $(FUZZ_BUILD)
