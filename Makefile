# Thin wrapper: `make demo`, `make test`, `make bench` work on a fresh Debian machine.
BUILD   ?= build/release
PRESET  ?= release
JOBS    ?= 2

.PHONY: all deps build test demo bench docs man golden-update asan tsan format clean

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

# The threaded code (stages side by side, worker pools) under ThreadSanitizer.
tsan: deps
	cmake --preset tsan && cmake --build --preset tsan -j $(JOBS) && ctest --preset tsan

format:
	find lib tools tests bench -name '*.[ch]pp' | xargs clang-format -i

clean:
	rm -rf build demo-out
