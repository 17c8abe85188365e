# Thin wrapper: `make demo`, `make test`, `make bench` work on a fresh Debian machine.
BUILD   ?= build/release
PRESET  ?= release
JOBS    ?= 2

.PHONY: all deps build test demo bench docs man golden-update asan asan-ci tsan fuzz \
        compare-compilers format clean

all: build

deps:
	@scripts/install-deps -q

$(BUILD)/CMakeCache.txt: | deps
	cmake --preset $(PRESET) >/dev/null

build: deps $(BUILD)/CMakeCache.txt
	cmake --build --preset $(PRESET) -j $(JOBS)

test: build
	ctest --preset $(PRESET)

demo: build
	scripts/demo

bench: build
	scripts/bench

docs: build
	scripts/make-docs

man: build
	scripts/make-man

golden-update: build
	UPDATE_GOLDEN=1 ctest --preset $(PRESET) -L golden

asan: deps
	cmake --preset asan && cmake --build --preset asan -j $(JOBS) && ctest --preset asan

# CI's sanitized suite: the address+undefined build, every test but the heaviest (labels
# slow and heavy).
asan-ci: deps
	cmake --preset asan >/dev/null && cmake --build --preset asan -j $(JOBS) && \
	ctest --preset asan-ci

# libFuzzer targets (clang, ASan+UBSan), each run FUZZ_SECONDS seconds (tests/fuzz).
FUZZ_SECONDS ?= 60
fuzz: deps
	cmake --preset fuzz >/dev/null && cmake --build --preset fuzz -j $(JOBS) && \
	FUZZ_SECONDS=$(FUZZ_SECONDS) scripts/fuzz

# The Clang build must give the GCC build's bytes: the golden outputs (blessed with GCC)
# checked with a Clang build.
compare-compilers: deps
	cmake --preset clang >/dev/null && cmake --build --preset clang -j $(JOBS) && \
	ctest --preset clang-golden

# The threaded code (stages side by side, worker pools) under ThreadSanitizer.
tsan: deps
	cmake --preset tsan && cmake --build --preset tsan -j $(JOBS) && ctest --preset tsan

format:
	find lib tools tests bench -name '*.[ch]pp' | xargs clang-format -i

clean:
	rm -rf build demo-out
