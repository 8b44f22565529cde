#!/usr/bin/env bash
# Builds the fuzz preset and runs every fuzzer for RUNS executions (default 1000000), one at a
# time on one job, each from a scratch copy of its seed corpus (the repository's corpus is not
# touched); VGR_FUZZ_SECONDS caps each fuzzer's time (0, the default: no cap). Prints a table
# of executions, time, findings and the 1-minute load average at each fuzzer's start and end;
# exits non-zero when any fuzzer found a crash, a hang (-timeout) or a broken verdict. Findings
# are written into build/fuzz/findings/TARGET/; copy a fixed one into tests/fuzz/corpus/TARGET/
# as a regression.
#   tools/reliability/run-fuzzers.sh [RUNS] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-1000000}
seconds_cap=${VGR_FUZZ_SECONDS:-0}
[ $# -gt 0 ] && shift
all=(scene_json gain_profile_json limits_json cell_file recording_session pcd
     stereo_calibration_yaml hand_eye_calibration_yaml command_line egm_parser)
if [ $# -gt 0 ]; then targets=("$@"); else targets=("${all[@]}"); fi

cmake --preset fuzz >/dev/null
nice cmake --build --preset fuzz -j2
work=build/fuzz/campaign
rm -rf "$work" && mkdir -p "$work"
status=0
printf '%-28s %12s %8s %9s  %s\n' fuzzer executions seconds findings 'load (1-min average at start, end)'
for t in "${targets[@]}"; do
  corpus="$work/$t"
  mkdir -p "$corpus" "build/fuzz/findings/$t"
  if [ "$t" = egm_parser ]; then
    build/fuzz/bin/egm_fuzz_seeds "$corpus" >/dev/null  # its seeds are generated in code
    seeds=()
  else
    seeds=("tests/fuzz/corpus/$t")
  fi
  log="$work/$t.log"
  start=$(date +%s)
  load_start=$(cut -d' ' -f1 /proc/loadavg)
  # -rss_limit_mb: a parser that allocates what a header claims shows up as an out-of-memory.
  if nice build/fuzz/bin/fuzz_$t -runs="$runs" -max_total_time="$seconds_cap" -timeout=10 \
      -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
      -artifact_prefix="build/fuzz/findings/$t/" "$corpus" "${seeds[@]}" >"$log" 2>&1; then
    found=0
  else
    found=1
    status=1
  fi
  seconds=$(( $(date +%s) - start ))
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
  load_end=$(cut -d' ' -f1 /proc/loadavg)
  printf '%-28s %12s %8s %9s  %s, %s\n' "fuzz_$t" "$execs" "$seconds" "$found" "$load_start" "$load_end"
  [ $found -eq 0 ] || tail -30 "$log" >&2
done
exit $status
