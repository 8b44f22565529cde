#!/usr/bin/env bash
# Builds and runs the test suite under the sanitizers: the `asan` preset (AddressSanitizer and
# UndefinedBehaviorSanitizer, every test) and the `tsan` preset (ThreadSanitizer, the tests
# labelled threads). Prints the build and test time of each and the
# machine's load, so that the figures can be read against how busy the machine was. Extra
# arguments go to ctest (e.g. -R test_core to run a part).
#   tools/reliability/run-sanitizers.sh [asan|tsan|both] [CTEST_ARGS...]
set -uo pipefail
cd "$(dirname "$0")/../.."
which=${1:-both}
[ $# -gt 0 ] && shift
case "$which" in
  asan) presets=(asan) ;;
  tsan) presets=(tsan) ;;
  both) presets=(asan tsan) ;;
  *) echo "run-sanitizers.sh: expected asan, tsan or both, not '$which'" >&2; exit 2 ;;
esac
jobs=${VGR_JOBS:-2}
# On a machine with sched_autogroup, nice acts only inside this session's group: lower the
# group's weight too (the whole session's, as other engineers' builds on this machine do).
if [ -w /proc/$$/autogroup ]; then echo 10 > /proc/$$/autogroup; fi
status=0
summary=()
for preset in "${presets[@]}"; do
  echo "== $preset: load before: $(cut -d' ' -f1-3 /proc/loadavg)"
  start=$(date +%s)
  cmake --preset "$preset" >/dev/null || exit 1
  nice cmake --build --preset "$preset" -j"$jobs" || exit 1
  built=$(date +%s)
  # One test at a time: sanitized GUI tests are several times slower than release ones.
  nice ctest --preset "$preset" "$@"
  result=$?
  [ $result -eq 0 ] || status=1
  done_=$(date +%s)
  summary+=("$(printf '%-5s build %5d s  tests %5d s  result %s  load after %s' "$preset" \
    $((built - start)) $((done_ - built)) "$([ $result -eq 0 ] && echo pass || echo FAIL)" \
    "$(cut -d' ' -f1-3 /proc/loadavg)")")
done
printf '%s\n' "${summary[@]}"
exit $status
