# Front door. `make demo` and `make test` work from a clean clone.
BUILD     ?= build
JOBS      ?= $(shell nproc)
CMAKE_ARGS ?=
CTEST_ARGS ?=
# Paths relative to the checkout, so every clone shares one compiler cache.
export CCACHE_BASEDIR := $(CURDIR)

.PHONY: all build setup configure test demo bench fuzz firmware clean format tidy

all: build

setup:
	@scripts/setup.sh

$(BUILD)/build.ninja:
	@scripts/setup.sh --check >/dev/null 2>&1 || scripts/setup.sh
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS)

configure: $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) $(CTEST_ARGS)

demo: build
	@scripts/demo.sh $(BUILD)

bench: build
	@scripts/bench.sh $(BUILD)

fuzz: build
	@scripts/fuzz.sh $(BUILD) long

firmware: configure
	cmake --build $(BUILD) -j $(JOBS) --target firmware

clean:
	rm -rf $(BUILD)

format:
	git ls-files '*.cpp' '*.hpp' | xargs clang-format -i
