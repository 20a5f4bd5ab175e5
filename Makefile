# The two set-up commands: `make run` (install what is missing, build, run the main example)
# and `make test` (build and run every test).  CMake does the building, in build/.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DSQUEAL_WERROR=ON
SQUEAL = $(BUILD)/squeal
MAKEFLAGS += --no-print-directory

.PHONY: run test build deps clean

deps:
	@bash scripts/install-deps.sh

build:
	@cmake -S . -B $(BUILD) $(CMAKE_FLAGS) >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)

run: deps build
	@bash examples/run-main.sh $(SQUEAL) out

test: build
	@cd $(BUILD) && ctest --output-on-failure -j 2

clean:
	rm -rf $(BUILD) out
