#!/usr/bin/env bash
# The long run of the operator monkey: SEEDS seeds (default 84) of ACTIONS random operator
# actions each (default 120, so 10080 in all) on the real session in lockstep on the simulated
# cell, every invariant checked after every action (tests/closedloop/OperatorMonkey.h). ctest
# runs 3 seeds of 40. Exits non-zero when any seed broke an invariant.
#   tools/reliability/run-monkey.sh [SEEDS [ACTIONS [FIRST_SEED]]]
set -euo pipefail
cd "$(dirname "$0")/../.."
nice cmake --build --preset release -j2 --target test_closedloop_operator_monkey
exec nice build/release/bin/test_closedloop_operator_monkey "${1:-84}" "${2:-120}" "${3:-1}"
