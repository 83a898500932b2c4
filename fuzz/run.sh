#!/usr/bin/env bash
# Runs every fuzz target (or the ones named) for a bounded time each, on the stable toolchain:
#   fuzz/run.sh [SECONDS] [TARGET...]        (default: 60 s each, all targets)
# Each target starts from its committed seeds (fuzz/seeds/TARGET) and grows its corpus in
# fuzz/corpus/TARGET (not committed). A crash stops the run with a non-zero exit and leaves
# the input in fuzz/artifacts/TARGET. The last line of each log (fuzz/logs/TARGET.log) gives
# the executions: `Done N runs in S second(s)`.
set -euo pipefail
cd "$(dirname "$0")"
seconds="${1:-60}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
    targets=(urdf problem_yaml scenario_yaml goals_json input_csv run_file dense_qp mesh srdf server motionbenchmaker)
fi
# cargo fuzz passes -Z flags to rustc; the stable toolchain takes them with this set.
export RUSTC_BOOTSTRAP=1
command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz --locked
mkdir -p logs
for target in "${targets[@]}"; do
    mkdir -p "corpus/$target"
    echo "== $target, ${seconds} s"
    # rss_limit: a bad input must not be able to take the machine's memory; timeout: nor hang.
    cargo fuzz run "$target" "corpus/$target" "seeds/$target" -- \
        -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
        >"logs/$target.log" 2>&1 || { tail -40 "logs/$target.log"; exit 1; }
    grep -E "^Done|stat::number_of_executed_units|stat::peak_rss_mb" "logs/$target.log" || true
done
