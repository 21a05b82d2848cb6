# The two set-up commands of the README. Both install the Debian packages first, so they work on
# a fresh Debian 12 machine (as root or with sudo).
PRESET ?= release
JOBS ?= $(shell nproc)
BDPGO := build/$(PRESET)/apps/bdpgo/bdpgo

.PHONY: all deps configure build demo test asan format clean

all: build

deps:
	bash scripts/install-deps.sh

configure: deps
	cmake --preset $(PRESET)

build: configure
	cmake --build --preset $(PRESET) -j $(JOBS)

demo: build
	$(BDPGO) demo

test: build
	ctest --preset $(PRESET) -j $(JOBS)

# The sanitizer build of the whole suite.
asan:
	$(MAKE) test PRESET=asan

format:
	bash scripts/format.sh

clean:
	rm -rf build
