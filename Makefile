# The two commands of the README (`make demo`, `make test`), `make bench` and `make evaluation`. Each installs the Debian
# packages it needs (scripts/install_deps.sh) and builds in the catkin workspace build/ws.
SHELL := /bin/bash
WS := build/ws
PKG := $(WS)/src/da_bsp_planner
CATKIN_ARGS := -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release \
  -Dda_bsp_planner_REPO_ROOT=$(CURDIR)
JOBS ?= 2

.PHONY: all deps sync build demo test bench fuzz evaluation evaluation-live calibration realdata evo active-localization aliasing-maps clean
all: build

deps:
	bash scripts/install_deps.sh

# The workspace holds a copy of the package, synced on every build: a link back to the repository
# would put the workspace inside the package it builds, and ROS's resource lookup (roslaunch,
# rostest, rosrun) walks such a loop until it finds every file many times over. config/ stays a
# link, so that world files reach ../shared/data beside the repository.
sync:
	mkdir -p $(PKG)
	[ ! -L $(PKG)/config ] || rm $(PKG)/config  # a link in earlier workspaces
	rsync -a --no-times --checksum --delete --exclude /build --exclude /.git ./ $(PKG)/  # a changed file gets a new mtime, so make rebuilds it

build: deps sync
	start=$$(date +%s) && cd $(WS) && catkin_make $(CATKIN_ARGS) -j$(JOBS) && \
	  echo "[time] catkin_make: $$(( $$(date +%s) - start )) s"

# The main job: the closed loop in the simulated four-floor building (simulator, DA-BSP planner,
# executive; headless, on its own ROS master port), then the paper's abstract example (Table 1, Fig. 3).
# A free ROS master port of its own, so that it never joins a master already running; it fails,
# saying so, unless the closed loop found the true floor.
demo: build
	mkdir -p build/demo
	port=$$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])') && \
	  source $(WS)/devel/setup.bash && export ROS_MASTER_URI=http://localhost:$$port && \
	  { timeout 600 roslaunch -p $$port da_bsp_planner sim_demo.launch 2>&1 | tee build/demo/sim_demo.log | \
	    grep --line-buffered -E "plan_and_execute:|grade_run:|FATAL|ERROR" || true; }
	@grep -qE "grade_run: true floor .*: found$$" build/demo/sim_demo.log || \
	  { echo "make demo: FAILED: the closed loop did not find the true floor (build/demo/sim_demo.log)"; exit 1; }
	$(WS)/devel/lib/da_bsp_planner/abstract_example \
	  --csv build/demo/table1.csv --figure-json build/demo/figure3.json
	/usr/bin/python3 scripts/plot_abstract_example \
	  build/demo/figure3.json build/demo/figure3.png
	@echo "wrote build/demo/table1.csv and build/demo/figure3.png"

# Every test; exits non-zero on any failure and ends with one line "N passed, N failed".
test: build
	CATKIN_ARGS="$(CATKIN_ARGS)" bash scripts/dev/run_tests.sh $(WS)

# Every libFuzzer target for FUZZ_SECONDS each (default 60): executions and crashes per target; a
# crash's input is left in build/fuzz/findings (keep it in test/fuzz_corpus/<target> once fixed).
FUZZ_SECONDS ?= 60
fuzz: deps build
	source $(WS)/devel/setup.bash && bash scripts/dev/run_fuzz.sh $(FUZZ_SECONDS)

bench: build
	cd $(WS) && catkin_make $(CATKIN_ARGS) -j$(JOBS) bench_core bench_laser
	bash scripts/dev/run_benchmarks.sh $(WS)
	/usr/bin/python3 scripts/dev/render_figures.py --take bench build/bench/bench.json

# The paper's evaluation over seeds (docs/evaluation.md) and its plots (docs/evaluation_*.png).
evaluation: build
	mkdir -p build/evaluation
	$(WS)/devel/lib/da_bsp_planner/evaluate --seeds 10 --samples 10 --trials 8 --out docs/evaluation.md \
	  --weights-csv build/evaluation/weights.csv --mixture-csv build/evaluation/mixture.csv
	/usr/bin/python3 scripts/plot_evaluation build/evaluation/weights.csv docs/evaluation_weights.png
	/usr/bin/python3 scripts/plot_mixture build/evaluation/mixture.csv docs/evaluation_mixture.png

# How honest the weights are (README, "Calibrated evidence"): 500 global localizations and DA updates
# per data set (the simulated worlds; the Intel log and the Olin bag as a 180-degree, 8 m laser sees
# them), the reliability diagram docs/calibration_reliability.png and build/calib/calibration.json.
# About 10 minutes on 2 cores. CALIBRATION_TRIALS overrides the count.
CALIBRATION_TRIALS ?= 500
calibration: build
	bash scripts/dev/run_calibration.sh $(WS) $(CALIBRATION_TRIALS)
	/usr/bin/python3 scripts/dev/render_figures.py --take calibration build/calib/calibration.json

# Whole runs on real logs whose map was made at another time (docs/realdata.md): the Wean Hall and
# Olin bags and five CARMEN buildings (map from the first half) tracked from a global localization as the node tracks them, every belief message scored
# against a reference; build/realdata/realdata.json (read by make bench), docs/realdata_<log>.png.
# The absolute pose error also by evo_ape (evo from PyPI, in the venv build/evo); then the simulator in
# a world that is not its map (scripts/dev/run_sim_mismatch.sh). About 12 minutes.
realdata: build evo
	bash scripts/dev/run_realdata.sh $(WS)
	bash scripts/dev/run_sim_mismatch.sh $(WS)
	/usr/bin/python3 scripts/dev/render_figures.py --take realdata build/realdata/realdata.json

evo:
	bash scripts/install_deps.sh --evo build/evo

# Active global localization (docs/active_localization.md): per world, ACTIVE_STARTS random free start
# poses with no belief, each policy from each (scripts/dev/run_active_localization.sh, two worlds at a
# time); the report, its figures and build/active_loc/active_loc.json.
ACTIVE_STARTS ?= 50
active-localization: build
	bash scripts/dev/run_active_localization.sh $(WS) $(ACTIVE_STARTS)
	/usr/bin/python3 scripts/dev/render_figures.py --take active_loc build/active_loc/active_loc.json

# The aliasing maps of the simulated worlds, cached next to their world files (config/worlds/
# <world>_aliasing_<floor>.yaml, git-ignored), where the node picks them up: published on
# aliasing_map/<floor> (RViz: the "aliasing" displays) and steering plan_action's map paths.
aliasing-maps: build
	for w in two_rooms two_corridors four_floors; do \
	  $(WS)/devel/lib/da_bsp_planner/aliasing_map --world config/worlds/$$w.yaml --simulated-laser || exit 1; done
	$(MAKE) sync  # the workspace's copy of config/, where the node reads them

# The same closed loop live: simulator, node and executive per run (about 5 min: 36 runs; docs/evaluation_live.md).
evaluation-live: build
	source $(WS)/devel/setup.bash && export PATH=/usr/bin:$$PATH && \
	  /usr/bin/python3 scripts/evaluate_live --trials 2 --out docs/evaluation_live.md

clean:
	rm -rf build
