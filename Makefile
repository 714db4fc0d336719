# Every target fetches MuJoCo first (once), so a fresh clone needs nothing else.
CARGO ?= cargo
MUJOCO_LIB := third_party/mujoco/lib/libmujoco.so

.PHONY: all build test bench bench-quick publish galleries speed weights mujoco clean

all: build

$(MUJOCO_LIB):
	./scripts/fetch-mujoco.sh

mujoco: $(MUJOCO_LIB)

build: $(MUJOCO_LIB)
	$(CARGO) build --release

test: $(MUJOCO_LIB)
	$(CARGO) test --release

# The main job: the paper-sim and ablation suites at full size into out/ (see README).
bench: build
	./scripts/bench.sh

# Every planner on the six scenarios, 10 trials: a first look.
bench-quick: build
	SUITES=quick ./scripts/bench.sh

# Copies finished suites from out/ to results/ (the committed results change only here).
publish:
	./scripts/publish.sh

# The full report pages of the published suites, rebuilt from their recorded seeds into
# out/galleries/ (results/ keeps two pictures a cell).
galleries: build
	./scripts/galleries.sh

# Speed and quality measurements of the parts (results/bench/, results/scenes/ ...).
speed: build
	./benchmarks/run.sh

weights: build
	./scripts/make-weights.sh

clean:
	$(CARGO) clean
