# FVSS: thin wrapper over CMake and ctest. `make demo` runs the main job, `make test` the tests.
BUILD      ?= build
SAN_BUILD  ?= build-sanitize
FUZZ_BUILD ?= build-fuzz
TSAN_BUILD ?= build-tsan
FUZZ_SECONDS ?= 60
JOBS       ?= $(shell nproc)
CMAKE_ARGS ?=
MAKEFLAGS  += --no-print-directory

# Every Debian package the project needs to build, test, run the demo and plot.
DEBIAN_PACKAGES := \
  build-essential cmake pkg-config ccache git \
  libgdal-dev gdal-bin libeigen3-dev libmeshoptimizer-dev libassimp-dev libcgal-dev \
  openmpi-bin libopenmpi-dev slurm-wlm munge \
  libopenscenegraph-dev openscenegraph \
  libgtest-dev libgmock-dev libbenchmark-dev \
  nlohmann-json3-dev libcli11-dev libpng-dev libexpat1-dev zlib1g-dev libzstd-dev libssl-dev \
  xvfb xauth xdotool libgl1-mesa-dri fonts-dejavu-core \
  ferret-datasets gnuplot-nox \
  clang libclang-rt-14-dev \
  nodejs chromium

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: all deps build install test bench bench-fly bench-export bench-mpi bench-scale soak soak-large fly-interactive sanitize tsan fuzz demo demo-database demo-fly clean FORCE

all: build

# Idempotent: one dpkg-query when everything is present; apt-get only for what is missing. Then
# the npm packages of the web clients the export tests use (tests/web/package.json: the glTF
# validator, CesiumJS, puppeteer-core), pinned by its lock file, installed again only when the
# lock file changed. npm comes with Node.js from some sources and as its own package in Debian.
WEB_CLIENTS := tests/web
deps:
	@installed=$$(dpkg-query -W -f='$${db:Status-Status} $${Package}\n' $(DEBIAN_PACKAGES) 2>/dev/null \
	    | awk '$$1 == "installed" { print $$2 }'); \
	missing=""; \
	for p in $(DEBIAN_PACKAGES); do echo "$$installed" | grep -qx "$$p" || missing="$$missing $$p"; done; \
	command -v npm >/dev/null || missing="$$missing npm"; \
	if [ -z "$$missing" ]; then echo "make deps: all $(words $(DEBIAN_PACKAGES)) packages present"; exit 0; fi; \
	echo "make deps: installing$$missing"; \
	$(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get update -q && \
	$(SUDO) env DEBIAN_FRONTEND=noninteractive apt-get install -y -q $$missing
	@if [ $(WEB_CLIENTS)/node_modules/.package-lock.json -nt $(WEB_CLIENTS)/package-lock.json ]; then \
	  echo "make deps: the web clients' npm packages are present"; \
	else \
	  echo "make deps: installing the web clients' npm packages"; \
	  npm ci --prefix $(WEB_CLIENTS) --no-audit --no-fund --loglevel=error; \
	fi

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS)

build: $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# fvss-db and fvss-fly in $(PREFIX)/bin, the project's data (aircraft, configs, routes, check-case
# states) and the default aircraft model in $(PREFIX)/share/fvss.
PREFIX ?= /usr/local
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

# The suite, then every fuzzer for TEST_FUZZ_SECONDS (make fuzz) so a decoder's regression shows.
TEST_FUZZ_SECONDS ?= 20
test: deps
	$(MAKE) build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)
	$(MAKE) fuzz FUZZ_SECONDS=$(TEST_FUZZ_SECONDS)

# Benchmarks run one at a time so they do not compete for the cores they measure; paging_bench
# flies the shipped routes over the demo database, so it is built first. The viewer's
# (first frame with terrain, frame times while flying under Xvfb at 1280x720) fly the demo's
# database, FLY_BENCH_RUNS times FLY_BENCH_FRAMES frames: the demo's flight at 3000 m (little
# pages after the first view), then FLY_BENCH_ROUTE, low over the hills, where tiles page in all
# along (FLY_BENCH_ROUTE_FRAMES frames): its paging frames against the median.
FLY_BENCH_RUNS   ?= 5
FLY_BENCH_FRAMES ?= 600
FLY_BENCH_ROUTE  ?= data/routes/low_level_300m_agl.json
FLY_BENCH_ROUTE_FRAMES ?= 600
bench: build
	$(MAKE) demo-database
	cmake --build $(BUILD) --target bench -j 1
	$(MAKE) bench-fly
	$(MAKE) bench-export
	$(MAKE) bench-mpi
	$(MAKE) bench-scale

# The distributed build's overhead (tests/bench/mpi_bench.sh): the MPI_BENCH_SIZE synthetic
# built as 1 rank x 2 threads and as 2 MPI ranks x 1 thread, MPI_BENCH_RUNS times each,
# alternating: medians, each rank's peak resident set, and whether both are the same bytes.
MPI_BENCH_RUNS ?= 3
MPI_BENCH_SIZE ?= 8193
bench-mpi: build
	tests/bench/mpi_bench.sh $(FVSS_DB) mpirun $(BUILD)/bench-mpi $(MPI_BENCH_RUNS) $(MPI_BENCH_SIZE)

# Scaling past this machine, by simulation (tests/bench/scale_model.cpp): the 8193 synthetic's
# logged tile costs replayed on 16-4096 ranks for SCALE_SAMPLES samples; table and plot.
SCALE_SAMPLES ?= 1e11
bench-scale: build
	cmake --build $(BUILD) --target scale_model -j $(JOBS)
	tests/bench/scale_bench.sh $(FVSS_DB) mpirun $(BUILD)/tests/bench/scale_model $(BUILD)/bench-scale $(MPI_BENCH_SIZE) $(SCALE_SAMPLES)

# The exports' figures (tests/bench/export_bench.sh): the 16385 x 16385 synthetic database
# (5,461 tiles, built once into $(BUILD)/bench-export) exported to 3D Tiles EXPORT_BENCH_RUNS
# times and to osgb and flt EXPORT_BENCH_OSG_RUNS times (tens of minutes each), median seconds
# and bytes, then CesiumJS's time to its first finest-level tile, median of EXPORT_BENCH_RUNS.
EXPORT_BENCH_RUNS ?= 3
EXPORT_BENCH_OSG_RUNS ?= 1
EXPORT_BENCH_SIZE ?= 16385
bench-export: build
	tests/bench/export_bench.sh $(FVSS_DB) $(CURDIR)/tests/web $(BUILD)/bench-export $(EXPORT_BENCH_RUNS) \
	  $(EXPORT_BENCH_SIZE) $(EXPORT_BENCH_OSG_RUNS)

bench-fly:
	$(MAKE) demo-database
	tests/bench/fly_bench.sh $(FVSS_FLY) $(PAPER_CONFIG) $(DEMO_DB) $(BUILD)/bench-fly $(FLY_BENCH_RUNS) $(FLY_BENCH_FRAMES)
	tests/bench/fly_bench.sh $(FVSS_FLY) $(PAPER_CONFIG) $(DEMO_DB) $(BUILD)/bench-fly-route $(FLY_BENCH_RUNS) \
	  $(FLY_BENCH_ROUTE_FRAMES) $(FLY_BENCH_ROUTE)

# A soak (runtime/measure/soak_report.h): the demo database crossed back and forth at 300 m
# above the ground for SOAK_SECONDS of flight at SOAK_SPEED times real time, real loader threads,
# a budget that forces eviction; fails when memory grows, loads get slower, late tiles drift or
# files leak. The figures and a row a second in $(BUILD)/soak. (make test runs a short one.)
SOAK_SECONDS ?= 7200
SOAK_SPEED   ?= 24
SOAK_BUDGET  ?= 96M
SOAK_ROUTE   ?= data/routes/soak/crossings.json
soak: build
	$(MAKE) demo-database
	$(FVSS_FLY) $(PAPER_CONFIG) --database $(DEMO_DB) --headless --route $(SOAK_ROUTE) --duration $(SOAK_SECONDS) \
	  --speed $(SOAK_SPEED) --budget $(SOAK_BUDGET) --soak --report $(BUILD)/soak

# The same soak over the largest database a benchmark builds: make bench-export's 16385 x 16385
# synthetic (5,461 tiles, 717 MB, centred on Shenyang; built here when absent, a few minutes),
# crossed by data/routes/soak/crossings_large.json. Figures in $(BUILD)/soak-large.
LARGE_DEM := $(BUILD)/bench-export/synthetic_16385.tif
LARGE_DB  := $(BUILD)/bench-export/synthetic_16385.db
soak-large: build
	mkdir -p $(BUILD)/bench-export
	[ -f $(LARGE_DEM) ] || $(FVSS_DB) synth -o $(LARGE_DEM) --size 16385 -q
	[ -f $(LARGE_DB)/manifest.json ] || $(FVSS_DB) build $(LARGE_DEM) -o $(LARGE_DB) -q
	$(FVSS_FLY) $(PAPER_CONFIG) --database $(LARGE_DB) --headless --route data/routes/soak/crossings_large.json \
	  --duration $(SOAK_SECONDS) --speed $(SOAK_SPEED) --budget $(SOAK_BUDGET) --soak --report $(BUILD)/soak-large

# The viewer's real frame loop for FLY_INTERACTIVE_SECONDS in a window under Xvfb, hand-flown by
# X keyboard events over the demo database (tests/app/interactive_flight_test.cpp): every frame
# logged (--frames-csv), frame times and memory printed per part of the flight, the resident
# set's fitted growth judged. make test runs the same for 45 s over a small database.
FLY_INTERACTIVE_SECONDS ?= 600
FLY_INTERACTIVE_BUDGET  ?= 96M
fly-interactive: build
	$(MAKE) demo-database
	FVSS_INTERACTIVE_SECONDS=$(FLY_INTERACTIVE_SECONDS) FVSS_INTERACTIVE_CONFIG=$(CURDIR)/$(PAPER_CONFIG) \
	  FVSS_INTERACTIVE_DATABASE=$(CURDIR)/$(DEMO_DB) FVSS_INTERACTIVE_BUDGET=$(FLY_INTERACTIVE_BUDGET) \
	  $(BUILD)/tests/app/app_interactive_tests --gtest_filter='Interactive.*'

sanitize: deps
	cmake -S . -B $(SAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFVSS_SANITIZE=ON $(CMAKE_ARGS)
	cmake --build $(SAN_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=0:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(SAN_BUILD) --output-on-failure -j $(JOBS)

# The suite under ThreadSanitizer: the threaded pager, the build's worker pool, the viewer's
# loader threads. A race stops the test that found it (halt_on_error); tests/tsan.supp lists
# the suppressions, third-party code only, each with its reason.
tsan: deps
	cmake -S . -B $(TSAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFVSS_TSAN=ON $(CMAKE_ARGS)
	cmake --build $(TSAN_BUILD) -j $(JOBS)
	TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$(CURDIR)/tests/tsan.supp" \
	  ctest --test-dir $(TSAN_BUILD) --output-on-failure -j $(JOBS)

# libFuzzer with ASan/UBSan (clang), one fuzzer per decoder and per parser of a user's file
# (vehicle, initial state, configuration and route JSON, DAVE-ML models, vector features), FUZZ_SECONDS each; the corpora grow
# under $(FUZZ_BUILD)/fuzz-corpus. A finding stops the run non-zero and leaves the input as
# $(FUZZ_BUILD)/crash-*; replay it with `$(FUZZ_BUILD)/tests/fuzz/fuzz_tile FILE`.
FUZZERS := fuzz_tile fuzz_manifest fuzz_model fuzz_visual_sections fuzz_vehicle fuzz_initial_state fuzz_app_config fuzz_route \
  fuzz_daveml fuzz_features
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

# The demo (the main job): the Shenyang region from ETOPO5 through the paper's chain (ETOPO5 ->
# .img -> .dem -> database with detail synthesis to 30 m posts), then the paper's experiment
# (3000 m, 250 km/h) flown over it: in a window when there is a display, otherwise headless
# under Xvfb, writing the chase, cockpit and tower screenshots and the flight's CSV.
ETOPO5        ?= /usr/share/ferret-vis/data/etopo5.cdf
DEMO_BOUNDS   ?= 123.15,41.55,123.95,42.05
DEMO_CROP     ?= 122.9,41.3,124.2,42.3
DEMO_SPACING  ?= 30
# The demo flight (data/configs/shenyang_takeoff.json) starts at rest on Taoxian's runway 24 and
# takes off on the autopilot; headless, its screenshots are taken at three moments of it: on
# the runway, climbing out at about 300 m, and at the paper's 3000 m on its route.
DEMO_RUNWAY_SECONDS ?= 0.5
DEMO_CLIMB_SECONDS  ?= 80
DEMO_SECONDS  ?= 900
DEMO_CONFIG   ?= data/configs/shenyang_takeoff.json
# The paper's experiment as it is flown by the benchmarks, the soak and the interactive flight:
# trimmed at 3000 m from the start.
PAPER_CONFIG  ?= data/configs/shenyang.json
# ETOPO5 reads about 91 m at Taoxian, whose runway is surveyed at 52-60 m: the airfield is fitted
# to the terrain's level (its profile's 7.9 m rise kept) rather than cut 49 m into it.
DEMO_FEATURES ?= data/features/shenyang_zytx.geojson
DEMO_WORK     ?= out/db/work
DEMO_DB       ?= out/db/shenyang
DEMO_MODEL    ?= out/db/kitty_hawk_500.fvm
DEMO_F16      ?= out/db/f16.fvm
DEMO_OUT      ?= out/demo
FVSS_DB       := $(BUILD)/bin/fvss-db
FVSS_FLY      := $(BUILD)/bin/fvss-fly
XVFB_RUN      := xvfb-run -a -s "-screen 0 1280x720x24"
DEMO_BUILD_OPTIONS := --bounds $(DEMO_BOUNDS) --detail --spacing $(DEMO_SPACING) --detail-spacing $(DEMO_SPACING) --name shenyang \
  --city Shenyang,41.80,123.43 --features $(DEMO_FEATURES) --feature-heights fit

demo: deps
	$(MAKE) build
	$(MAKE) demo-database
	$(MAKE) demo-fly

demo-database: $(DEMO_DB)/manifest.json $(DEMO_MODEL) $(DEMO_F16)

# The aircraft the viewer draws: the parametric Kitty Hawk 500 with its moving parts.
$(DEMO_MODEL): $(FVSS_DB)
	@mkdir -p $(dir $@)
	$(FVSS_DB) model --default-aircraft $@ --quiet

# The F-16 of data/configs/shenyang_f16.json (its flight model is NASA's DAVE-ML F-16).
$(DEMO_F16): $(FVSS_DB)
	@mkdir -p $(dir $@)
	$(FVSS_DB) model --parametric f16 $@ --quiet

# ETOPO5 cropped to the region (with a margin) as ERDAS Imagine, then as a USGS DEM: the
# paper's .img -> .dem step, each a real file of its format that the next step reads.
$(DEMO_WORK)/shenyang.img: $(ETOPO5) $(FVSS_DB)
	@mkdir -p $(DEMO_WORK)
	$(FVSS_DB) convert $(ETOPO5) $@ --source-crs EPSG:4326 --bounds $(DEMO_CROP)

$(DEMO_WORK)/shenyang.dem: $(DEMO_WORK)/shenyang.img $(FVSS_DB)
	$(FVSS_DB) convert $< $@

# The build's options are an input too: the stamp is rewritten only when they change.
$(DEMO_WORK)/build-options: FORCE
	@mkdir -p $(DEMO_WORK)
	@echo '$(DEMO_BUILD_OPTIONS)' | cmp -s - $@ || echo '$(DEMO_BUILD_OPTIONS)' > $@

# The manifest is written last, so its presence means a complete database.
$(DEMO_DB)/manifest.json: $(DEMO_WORK)/shenyang.dem $(DEMO_WORK)/build-options $(DEMO_FEATURES) $(FVSS_DB)
	rm -rf $(DEMO_DB)
	$(FVSS_DB) build $< -o $(DEMO_DB) $(DEMO_BUILD_OPTIONS)

demo-fly:
	@mkdir -p $(DEMO_OUT)
	@if [ -n "$$DISPLAY" ]; then \
	  echo "make demo: flying in a window (keys: see README.md; Esc quits); the flight's CSV goes to $(DEMO_OUT)/flight.csv"; \
	  $(FVSS_FLY) $(DEMO_CONFIG) --database $(DEMO_DB) --csv $(DEMO_OUT)/flight.csv; \
	else \
	  echo "make demo: no display: flying from runway 24 headless under Xvfb into $(DEMO_OUT)/"; \
	  $(XVFB_RUN) $(FVSS_FLY) $(DEMO_CONFIG) --database $(DEMO_DB) --after $(DEMO_RUNWAY_SECONDS) --frame-step 0.1 \
	    --screenshot $(DEMO_OUT)/runway.png --screenshot-views chase,tower && \
	  $(XVFB_RUN) $(FVSS_FLY) $(DEMO_CONFIG) --database $(DEMO_DB) --after $(DEMO_CLIMB_SECONDS) --frame-step 0.1 \
	    --screenshot $(DEMO_OUT)/climb-out.png --screenshot-views chase && \
	  $(XVFB_RUN) $(FVSS_FLY) $(DEMO_CONFIG) --database $(DEMO_DB) --after $(DEMO_SECONDS) --frame-step 0.5 \
	    --screenshot $(DEMO_OUT)/shenyang.png --screenshot-views chase,cockpit,tower --csv $(DEMO_OUT)/flight.csv && \
	  echo "make demo: wrote $(DEMO_OUT)/runway-chase.png, runway-tower.png (on runway 24), climb-out.png (about 300 m)," \
	       "shenyang-chase.png, shenyang-cockpit.png, shenyang-tower.png (3000 m on the paper's route), flight.csv"; \
	fi

clean:
	rm -rf $(BUILD) $(SAN_BUILD) $(FUZZ_BUILD)
