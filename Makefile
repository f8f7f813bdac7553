# freetrim: a thin driver over CMake.
#   make run     install what is missing, build, mesh the reference capsule and run the main job
#   make test    build and run the test suite (ctest)
#   make verify  the verification studies (mesh levels, MMS order of accuracy, free-stream
#                preservation, cones, sphere, benchmark, robustness sweep, moving meshes, GCL,
#                deformation limit, temporal order, consistency, the five-case, mesh and
#                initial-angle studies), written under reports/verify/, with a pass/fail table at
#                the end (exit 1 if a check failed). Hours on 2 cores; studies resume if stopped.
#   make debug   Debug build with AddressSanitizer + UBSan in build-debug/, and its tests but the
#                mesher, command-line and verification ones (minutes each in Debug)
BUILD      ?= build
BUILD_TYPE ?= Release
NATIVE     ?= OFF
SANITIZE   ?= OFF
JOBS       ?= 2
# make run STEPS=N: stop the free oscillation after N time steps (default: run to trim)
STEPS      ?=
CASE       ?= cases/note_case3.json

# Debian 12 packages the project needs (shared/notes/platform.md).
DEPS = cmake g++ make pkg-config python3 time libvtk9-dev libosmesa6-dev libcgal-dev libeigen3-dev \
       nlohmann-json3-dev libcli11-dev libgmsh-dev libgtest-dev

.PHONY: all deps configure build test run verify debug clean

all: build

deps:
	@missing=$$(for p in $(DEPS); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:" $$missing; \
	  sudo=$$([ "$$(id -u)" = 0 ] || echo sudo); \
	  $$sudo apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$sudo apt-get install -y -qq $$missing; \
	fi

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DFREETRIM_NATIVE=$(NATIVE) \
	  -DFREETRIM_SANITIZE=$(SANITIZE)

build: configure
	cmake --build $(BUILD) -j$(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS) $(if $(TEST_EXCLUDE),-E '$(TEST_EXCLUDE)')

run: build
	$(BUILD)/bin/freetrim run $(CASE) $(if $(STEPS),--max-steps $(STEPS)) --out reports/runs/main
	$(BUILD)/bin/freetrim report reports/runs/main
	@echo "report: reports/runs/main/index.html"

verify: build
	mkdir -p reports/verify
	verify/mesh_levels.sh $(BUILD)/bin/freetrim reports/verify/mesh_levels
	$(BUILD)/bin/freetrim verify mms --json | tee reports/verify/mms.log
	$(BUILD)/bin/freetrim verify freestream-fixed --json | tee reports/verify/freestream_fixed.log
	$(BUILD)/bin/freetrim verify cone15 --json | tee reports/verify/cone15.log
	$(BUILD)/bin/freetrim verify cone20 --json | tee reports/verify/cone20.log
	$(BUILD)/bin/freetrim verify sphere --json | tee reports/verify/sphere.log
	$(BUILD)/bin/freetrim bench --json | tee reports/verify/bench.log
	$(BUILD)/bin/freetrim sweep cases/capsule_robustness_coarse.json --alpha 0:5:40 --impulsive --json \
	  --out reports/verify/robustness | tee reports/verify/robustness.log
	$(BUILD)/bin/freetrim verify freestream-moving --json | tee reports/verify/freestream_moving.log
	$(BUILD)/bin/freetrim verify gcl --level coarse --json | tee reports/verify/gcl.log
	$(BUILD)/bin/freetrim verify deformation-limit --json | tee reports/verify/deformation_limit.log
	$(BUILD)/bin/freetrim verify temporal-order --json | tee reports/verify/temporal_order.log
	$(BUILD)/bin/freetrim verify consistency --json | tee reports/verify/consistency.log
	$(BUILD)/bin/freetrim study cases/study_five_cases.json --out reports/verify/five_cases --json \
	  | tee reports/verify/study_five_cases.log
	$(BUILD)/bin/freetrim study cases/study_mesh_sensitivity.json --out reports/verify/mesh_sensitivity --json \
	  | tee reports/verify/study_mesh_sensitivity.log
	$(BUILD)/bin/freetrim study cases/study_initial_angles.json --out reports/verify/initial_angles --json \
	  | tee reports/verify/study_initial_angles.log
	python3 verify/summarize.py reports/verify

debug:
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp $(MAKE) test BUILD=build-debug \
	  BUILD_TYPE=Debug SANITIZE=ON TEST_EXCLUDE='^Mesher|^cli|^verify_|^bench_'

clean:
	rm -rf $(BUILD) build-debug
