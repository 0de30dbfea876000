# binloc: the two commands of the README, and the developers' targets.
#   make demo   install missing Debian packages, build, run the closed-loop simulation headless,
#               print the final estimate against the ground truth
#   make test   install, build, run every test (gtest, rostest, Python); non-zero on any failure
SHELL := /bin/bash
.PHONY: all deps build test demo bench fuzz soak clean

all: build

deps:
	@scripts/deps.sh

build: deps
	@scripts/build.sh

test: deps
	@scripts/test.sh

demo: build
	@scripts/demo.sh

bench: build
	@scripts/bench.sh

# libFuzzer + ASan/UBSan on every input path, FUZZ_SECONDS (600) per harness.
fuzz: deps
	@scripts/fuzz.sh

# sim.launch for SOAK_S (3600) s with faults injected on a schedule; report in out/soak/.
soak: build
	@scripts/soak.sh

clean:
	rm -rf catkin_ws/build catkin_ws/devel build
