# freetrim: a thin driver over CMake.
#   make run     install what is missing, build, mesh the reference capsule and run the main job
#                (again: the same case replaces its earlier outputs; another CASE into the same
#                folder is refused unless FORCE=1)
#   make test    build and run the test suite (ctest)
#   make verify  the verification suite and studies (verify/run_all.sh: mesh levels, MMS order of
#                accuracy, free-stream preservation, cones, sphere, benchmark, robustness and static
#                sweeps, moving meshes, GCL, deformation limit, temporal order, consistency, the
#                five-case, mesh and initial-angle studies), written under reports/verify/full/
#                with index.html, summary.json and a pass/fail table (exit 1 if a check failed).
#                Hours on 2 cores (the studies run many free oscillations to trim), so it resumes: a step that
#                finished in an earlier call with the same binary, case files and command line is
#                kept, and the studies keep their finished members. make verify FRESH=1: from nothing.
#   make verify QUICK=1  the same on coarse meshes with short runs, about 25 minutes, in
#                reports/verify/quick/ (CI runs it)
#   make debug   Debug build with AddressSanitizer + UBSan in build-debug/ of the unit tests (the
#                solver, files, cases, studies' arithmetic) and their run; the file readers under
#                the sanitizers are make fuzz's (the mesher, command-line and verification tests
#                take minutes each in Debug)
#   make scaling-doc  docs/scaling.md: the fine mesh's METIS partitions into 2 to 512 parts and the
#                model of a distributed iteration's efficiency (freetrim partition)
BUILD      ?= build
BUILD_TYPE ?= Release
NATIVE     ?= OFF
SANITIZE   ?= OFF
# make test WERROR=ON: compiler warnings are errors (CI builds so)
WERROR     ?= OFF
JOBS       ?= 2
# make install PREFIX=DIR: where the freetrim command (DIR/bin) and its case files (DIR/share/freetrim) go
PREFIX     ?= /usr/local
# make run STEPS=N: stop the free oscillation after N time steps (default: run to trim)
STEPS      ?=
CASE       ?= cases/note_case3.json
# make verify QUICK=1: the quick profile (reports/verify/quick); otherwise the full one (reports/verify/full)
PROFILE    := $(if $(filter-out 0 no,$(QUICK)),quick,full)

# Debian 12 packages the project needs (docs/platform.md).
DEPS = cmake g++ make pkg-config python3 time libvtk9-dev libosmesa6-dev libcgal-dev libeigen3-dev \
       nlohmann-json3-dev libnanoflann-dev libcli11-dev libgmsh-dev libgtest-dev ffmpeg chromium clang-format \
       libmetis-dev libopenmpi-dev openmpi-bin
# make fuzz only: clang with its sanitizer and OpenMP runtimes.
FUZZ_DEPS = clang libclang-rt-14-dev libomp-dev

# make fuzz   the libFuzzer targets (fuzz/: case file, .ftm, .vtu, .msh, checkpoint) built with clang
#             under ASan + UBSan in build-fuzz/, each run for FUZZ_SECONDS (default 60)
FUZZ_SECONDS ?= 60

.PHONY: all deps configure build test run verify debug clean bad-inputs-table scaling-doc fuzz install

all: build

deps:
	@missing=$$(for p in $(DEPS) $(EXTRA_DEPS); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:" $$missing; \
	  sudo=$$([ "$$(id -u)" = 0 ] || echo sudo); \
	  $$sudo apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$sudo apt-get install -y -qq $$missing; \
	fi

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DFREETRIM_NATIVE=$(NATIVE) \
	  -DFREETRIM_SANITIZE=$(SANITIZE) -DFREETRIM_WERROR=$(WERROR) -DCMAKE_INSTALL_PREFIX=$(PREFIX)

build: configure
	cmake --build $(BUILD) -j$(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS) $(if $(TEST_EXCLUDE),-E '$(TEST_EXCLUDE)')

run: build
	$(BUILD)/bin/freetrim run $(CASE) $(if $(STEPS),--max-steps $(STEPS)) $(if $(FORCE),--force) --out reports/runs/main
	$(BUILD)/bin/freetrim report reports/runs/main
	@echo "report: reports/runs/main/index.html"

verify: build
	verify/run_all.sh $(BUILD)/bin/freetrim reports/verify/$(PROFILE) $(PROFILE) $(if $(FRESH),fresh)

install: build
	cmake --install $(BUILD)

debug:
	$(MAKE) configure BUILD=build-debug BUILD_TYPE=Debug SANITIZE=ON
	cmake --build build-debug -j$(JOBS) --target unit_tests
	cd build-debug && LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
	  ctest --output-on-failure -j$(JOBS) -L unit --no-tests=error

# docs/bad_inputs.md: what each bad input gets, from the runs of tests/bad_inputs_test.sh.
# docs/scaling.md: the fine mesh's partitions and the scaling model on this machine
scaling-doc: build
	OMP_NUM_THREADS=1 $(BUILD)/bin/freetrim partition --level fine --parts 2,8,64,512 --markdown docs/scaling.md

bad-inputs-table: build
	tests/bad_inputs_test.sh $(BUILD)/bin/freetrim $(CURDIR) docs/bad_inputs.md

fuzz:
	$(MAKE) deps EXTRA_DEPS="$(FUZZ_DEPS)"
	cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
	  -DFREETRIM_FUZZ=ON
	cmake --build build-fuzz -j$(JOBS)
	fuzz/run.sh build-fuzz $(FUZZ_SECONDS)

clean:
	rm -rf $(BUILD) build-debug build-fuzz
