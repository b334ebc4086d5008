#!/bin/sh
# Full trial run for the README numbers: reactive vs plain grasp, TRIALS (default 20) seeded trials per object and
# method. Needs the workspace's devel space sourced. Usage: run_reactive_grasp_trials.sh [TRIALS] [SEED]
set -e
TRIALS=${1:-20}
SEED=${2:-1}
exec rostest --text pr2_sim_bullet reactive_grasp_trials.test trials:="$TRIALS" seed:="$SEED"
