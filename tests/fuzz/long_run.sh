#!/usr/bin/env bash
# A long run of one fuzz target (the README's table of long runs comes from these lines): the
# target built by `run.sh build` in WORK_DIR runs at nice 19 on a copy of its seed corpus until
# RUNS executions (10 M by default) or SECONDS, whichever comes first, and one line is appended to
# WORK_DIR/long_runs.txt: the target, executions, seconds, libFuzzer's last cov: (edges) and ft:
# (features) figures, the corpus size and the findings (crash-*, leak-*, timeout-*, oom-* files).
#   long_run.sh SOURCE_DIR WORK_DIR TARGET SECONDS [RUNS]
set -euo pipefail
source_dir=$1
work=$2
target=$3
seconds=$4
runs=${5:-10000000}
# shellcheck source=target_inputs.sh
source "$source_dir/tests/fuzz/target_inputs.sh"
fuzz_inputs "$source_dir" "$target"  # seed_corpus, dictionary
corpus="$work/long-corpus-$target"
findings="$work/long-findings-$target"
rm -rf "$corpus" "$findings"
mkdir -p "$findings"
cp -r "$seed_corpus" "$corpus"
log="$work/long_$target.log"
start=$(date +%s)
status=0
(cd "$findings" && nice -n 19 "$work/build/tests/fuzz/fuzz_$target" -runs="$runs" -max_total_time="$seconds" \
    -print_final_stats=1 "${dictionary[@]}" "$corpus" >"$log" 2>&1) || status=$?
elapsed=$(($(date +%s) - start))
executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
last=$(grep -E '^#[0-9]+' "$log" | tail -n 1)
cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")
# slow-unit-* files (an input that took over 10 s, as a loaded machine makes them) are not findings.
found=$(find "$findings" -type f \( -name "crash-*" -o -name "leak-*" -o -name "timeout-*" -o -name "oom-*" \) | wc -l)
echo "$target executions=${executions:-?} seconds=$elapsed cov=${cov:-?} ft=${ft:-?} corpus=$(ls "$corpus" | wc -l) findings=$found exit=$status" |
    tee -a "$work/long_runs.txt"
