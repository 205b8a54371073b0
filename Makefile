# The two README commands: `make demo` and `make test`. Everything else is a helper.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build test validate validate-long demo sanitize sanitize-core clean

all: build

deps:
	@./tools/install_deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > $(BUILD).configure.log 2>&1 \
	  || (cat $(BUILD).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# Unit and integration tests (everything but the long `validation` label).
test: build
	@cd $(BUILD) && ctest -LE 'validation|long' --output-on-failure -j $(JOBS) --timeout 600

# Long validations: peer comparisons with rnx2rtkp, 10-minute simulations.
validate: build
	@cd $(BUILD) && ctest -L validation --output-on-failure -j $(JOBS) --timeout 1800

# The longest goal runs (3DLA 10-minute, 3-seed tables; hours of CPU): not in CI.
validate-long: build
	@cd $(BUILD) && ctest -L long --output-on-failure -j $(JOBS)

demo: build
	@$(BUILD)/bin/canyon demo --out $(BUILD)/demo

# Address + undefined-behaviour sanitizer build of the unit tests, in its own folder.
sanitize: deps
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCANYON_SANITIZE=address,undefined \
	  > build-asan.configure.log 2>&1 || (cat build-asan.configure.log; exit 1)
	@cmake --build build-asan -j $(JOBS)
	@cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tools/lsan_suppressions.txt \
	  ctest -LE 'validation|slow|long' --output-on-failure -j $(JOBS) --timeout 900

# The library unit tests alone under the sanitizers (core, RINEX, ephemeris, LAMBDA, RTK, LIO,
# LiDAR front end, 3DLA): 209 tests, about half of the full sanitizer build (~18 minutes on
# 2 cores), what CI can afford.
# Test binaries not built here appear in ctest as <target>_NOT_BUILT and are left out.
SANITIZE_CORE_TESTS = core_test ephemeris_test rinex_test lambda_test rtk_test lio_test \
  lidar_frontend_test tdla_test tdla_evaluate_test
sanitize-core: deps
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCANYON_SANITIZE=address,undefined \
	  > build-asan.configure.log 2>&1 || (cat build-asan.configure.log; exit 1)
	@cmake --build build-asan -j $(JOBS) --target $(SANITIZE_CORE_TESTS)
	@cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tools/lsan_suppressions.txt \
	  ctest -LE 'validation|slow|long' -E '_NOT_BUILT' --output-on-failure -j $(JOBS) --timeout 900

clean:
	rm -rf $(BUILD) build-asan
