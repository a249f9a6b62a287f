# Two commands set up everything on a fresh Debian 12 machine: `make render` and `make test`.
BUILD      ?= build
ASAN_BUILD ?= build-asan
JOBS       ?= $(shell nproc)
CMAKE_GEN  := -G Ninja

.PHONY: deps configure-tracer tracer configure build render test configure-asan sanitize bench bench-smoke clean fuzz tsan format format-check

# `make render` builds the `tracer` command alone (no GoogleTest, no Google Benchmark); `make build` and
# `make test` turn the test suites and the benchmarks on in the same folder, so nothing is built twice.
deps:
	@bash scripts/install-deps.sh

configure-tracer: deps
	@cmake -S . -B $(BUILD) $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=Release -DTT_BUILD_TESTS=OFF -DTT_BENCH=OFF >/dev/null

tracer: configure-tracer
	@cmake --build $(BUILD) -j $(JOBS) --target tracer

render: tracer
	@bash scripts/render-default.sh $(BUILD)

configure:
	@bash scripts/install-deps.sh tests bench
	@cmake -S . -B $(BUILD) $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=Release -DTT_BUILD_TESTS=ON -DTT_BENCH=ON >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The sanitizer build: the same suites under AddressSanitizer and UndefinedBehaviorSanitizer, built with
# clang and instrumented for libFuzzer as well, so `make fuzz` builds its three targets in the same folder
# instead of the libraries a second time. -O1 with line tables only: stack traces keep files and lines.
# ASan options: new_delete_type_mismatch is off because OpenImageIO 2.4's TextureSystem::destroy frees
# the object it made with a sized delete of the base class (inside libOpenImageIO); every other check,
# leak detection included, stays on, with the leaks inside OpenImageIO listed in tests/sanitizer/lsan.supp.
# Left out under the sanitizers: the scene-quality suites, which assert image-quality numbers that the
# Release run holds; the same scenes still render under the sanitizers in the packet-render tests, with
# every filter. docs/ci.md has what each choice costs.
SAN_SKIP := ^Scenes/SceneQuality\.|^SceneQualityCentred\.
SAN_BUILD_TYPE := -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
ASAN_OPTIONS_CI := detect_leaks=1:abort_on_error=1:new_delete_type_mismatch=0
LSAN_OPTIONS_CI := suppressions=$(CURDIR)/tests/sanitizer/lsan.supp:print_suppressions=0
configure-asan:
	@bash scripts/install-deps.sh tests fuzz
	@CC=clang CXX=clang++ cmake -S . -B $(ASAN_BUILD) $(CMAKE_GEN) $(SAN_BUILD_TYPE) -DTT_SANITIZE=ON -DTT_FUZZ=ON \
	  -DTT_BUILD_TESTS=ON -DTT_BENCH=OFF >/dev/null
sanitize: configure-asan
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
	rm -rf $(BUILD) $(ASAN_BUILD) $(TSAN_BUILD) out

# The tree's C++ style (.clang-format): `format` applies it to every tracked source, `format-check` (CI)
# fails naming each file and line that differs from it.
format:
	@bash scripts/install-deps.sh format
	@git ls-files '*.cpp' '*.h' '*.inc' | xargs clang-format -i
format-check:
	@bash scripts/install-deps.sh format
	@git ls-files '*.cpp' '*.h' '*.inc' | xargs clang-format --dry-run --Werror

# Each libFuzzer target (scene loader, image loader, lookup parser) for FUZZ_SECONDS, all at once, in the
# sanitizer build's folder; kept regression inputs are replayed first. Any crash fails.
FUZZ_SECONDS ?= 60
fuzz: configure-asan
	@FUZZ_BUILD=$(ASAN_BUILD) FUZZ_SECONDS=$(FUZZ_SECONDS) JOBS=$(JOBS) bash scripts/fuzz.sh

# The renderer under ThreadSanitizer: only `tracer` is built, then a small scene is rendered on 2 threads.
# Any race report fails (halt_on_error); scripts/tsan.supp says what is suppressed and why.
TSAN_BUILD ?= build-tsan
tsan: deps
	@cmake -S . -B $(TSAN_BUILD) $(CMAKE_GEN) $(SAN_BUILD_TYPE) -DTT_BUILD_TESTS=OFF -DTT_BENCH=OFF \
	  -DCMAKE_CXX_FLAGS="-fsanitize=thread -fno-omit-frame-pointer" -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread >/dev/null
	@cmake --build $(TSAN_BUILD) -j $(JOBS) --target tracer
	@TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$(CURDIR)/scripts/tsan.supp $(TSAN_BUILD)/cli/tracer render scenes/default.json \
	  --res 96x54 --spp 2 --threads 2 -o $(TSAN_BUILD)/tsan-default.exr
