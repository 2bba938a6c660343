# FVSS: thin wrapper over CMake and ctest. `make demo` runs the main job, `make test` the tests.
BUILD      ?= build
SAN_BUILD  ?= build-sanitize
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

.PHONY: all deps build test bench sanitize demo clean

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

demo: deps
	$(MAKE) build
	@echo "make demo: the Shenyang flight is not built yet (issues 4 and 5 add it)"

clean:
	rm -rf $(BUILD) $(SAN_BUILD)
