# Two commands set up everything on a fresh Debian 12 machine: `make render` and `make test`.
BUILD      ?= build
ASAN_BUILD ?= build-asan
JOBS       ?= $(shell nproc)
CMAKE_GEN  := -G Ninja

.PHONY: deps configure build render test sanitize bench bench-smoke clean fuzz tsan

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

render: build
	@bash scripts/render-default.sh $(BUILD)

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The same tests built with AddressSanitizer and UndefinedBehaviorSanitizer.
# new_delete_type_mismatch is off because OpenImageIO 2.4's own TextureSystem::destroy frees the object
# it made with a sized delete of the base class (inside libOpenImageIO, not in this project's code);
# every other ASan check, leak detection included, stays on. Leaks inside OpenImageIO itself are listed in
# tests/sanitizer/lsan.supp. Allocation stacks are ASan's fast (frame-pointer) ones: the full unwinder,
# which the PNG reader's suppression once needed to see through libraries built without frame pointers,
# made every allocation of the sanitized runs slow (the CLI tests took 2.5x the CPU time) and that leak
# no longer reproduces (lookup and render of tests/bad_inputs/images/truncated.png report none either
# way). Should a suppressed leak return with a stack too short to match, the run fails and names it.
# The sanitizer builds use -O1 with line tables only (-g1: stack traces keep their files and lines): on the
# heaviest files (scene_schema.cpp, cmd_footprint.cpp, texture_cli_test.cpp) that compiles in 57 % of the
# time -O2 -g takes, and CI's time goes mostly to building.
# Left out under the sanitizers: the scene-quality suites, which assert image-quality numbers (the Release
# run holds them) by rendering the shipped scenes with every filter and their references. Under the
# sanitizers the same scenes still render (PacketRender.SameBitsInArraysOnEveryShippedSceneAndFilter: five
# filters, both paths), every filter still runs in the texture suites, and reference renders in the
# merge and reference-cache tests. They were ~165 of the sanitizer run's ~1130 test CPU-seconds, which
# kept .ci/run over its 30 minutes on a slower machine (an AMD EPYC, 1896 s on 2026-12-22).
SAN_SKIP := ^Scenes/SceneQuality\.|^SceneQualityCentred\.
SAN_BUILD_TYPE := -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
ASAN_OPTIONS_CI := detect_leaks=1:abort_on_error=1:new_delete_type_mismatch=0
LSAN_OPTIONS_CI := suppressions=$(CURDIR)/tests/sanitizer/lsan.supp:print_suppressions=0
sanitize: deps
	@cmake -S . -B $(ASAN_BUILD) $(CMAKE_GEN) $(SAN_BUILD_TYPE) -DTT_SANITIZE=ON -DTT_BENCH=OFF >/dev/null
	@cmake --build $(ASAN_BUILD) -j $(JOBS)
	@ASAN_OPTIONS=$(ASAN_OPTIONS_CI) LSAN_OPTIONS=$(LSAN_OPTIONS_CI) UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(ASAN_BUILD) --output-on-failure -j $(JOBS) -E '$(SAN_SKIP)'

# The sweep's references and renders run on Dask (bench/scale_out.py): a LocalCluster on this machine
# unless DASK_SCHEDULER names a scheduler (tcp://host:8786), or none to keep them in one process.
DASK_SCHEDULER ?=
bench: build
	@DASK_SCHEDULER=$(DASK_SCHEDULER) bash bench/run.sh $(BUILD)

# The sweep on one scene at 48x48: what CI runs so the benchmark cannot rot.
bench-smoke: build
	@BENCH_SMOKE=1 bash bench/run.sh $(BUILD)

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) out

# Each libFuzzer target (scene loader, image loader, lookup parser) for FUZZ_SECONDS, built with clang
# in its own folder; kept regression inputs are replayed first. Any crash fails.
FUZZ_BUILD   ?= build-fuzz
FUZZ_SECONDS ?= 60
fuzz: deps
	@FUZZ_BUILD=$(FUZZ_BUILD) FUZZ_SECONDS=$(FUZZ_SECONDS) JOBS=$(JOBS) bash scripts/fuzz.sh

# The renderer under ThreadSanitizer: only `tracer` is built, then a small scene is rendered on 2 threads.
# Any race report fails (halt_on_error); scripts/tsan.supp says what is suppressed and why.
TSAN_BUILD ?= build-tsan
tsan: deps
	@cmake -S . -B $(TSAN_BUILD) $(CMAKE_GEN) $(SAN_BUILD_TYPE) \
	  -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer" -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread >/dev/null
	@cmake --build $(TSAN_BUILD) -j $(JOBS) --target tracer
	@TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$(CURDIR)/scripts/tsan.supp $(TSAN_BUILD)/tracer/tracer render scenes/default.json \
	  --res 96x54 --spp 2 --threads 2 -o $(TSAN_BUILD)/tsan-default.exr
