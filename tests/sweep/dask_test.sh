#!/usr/bin/env bash
# The Dask engine for real: a scheduler and two workers on 127.0.0.1, a sweep through
# `castor sweep --engine dask`, one worker killed (SIGKILL) mid-sweep, every run finishes; the
# scheduler and the other worker stopped by their pids. Usage: dask_test.sh CASTOR_BINARY SOURCE_DIR
set -euo pipefail
castor=$1
src=$2
command -v dask >/dev/null || { echo "dask_test: dask is not installed (tools/install_deps.sh installs python3-distributed)" >&2; exit 1; }
S=$(mktemp -d /tmp/castor_dask_test.XXXXXX)
pids=()
on_exit() {
  status=$?
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ "$status" -ne 0 ]; then
    echo "dask_test: failed; logs in $S" >&2
    tail -n 15 "$S"/*.log >&2 || true
  else
    rm -rf "$S"
  fi
}
trap on_exit EXIT

port=$((20000 + RANDOM % 20000))
dask scheduler --host 127.0.0.1 --port "$port" --no-dashboard > "$S/scheduler.log" 2>&1 &
pids+=($!)
for _ in $(seq 150); do grep -q "Scheduler at" "$S/scheduler.log" && break; sleep 0.2; done
for w in 1 2; do
  dask worker "tcp://127.0.0.1:$port" --host 127.0.0.1 --nworkers 1 --nthreads 1 --no-nanny --no-dashboard \
    --name "w$w" --local-directory "$S/worker$w" > "$S/worker$w.log" 2>&1 &
  pids+=($!)
done
worker1=${pids[1]}
for _ in $(seq 150); do
  [ "$(grep -l "Starting established connection" "$S"/worker*.log 2>/dev/null | wc -l)" -eq 2 ] && break
  sleep 0.2
done

cat > "$S/short.toml" <<SCENE
extends = "$src/scenes/alternate.toml"
[simulation]
duration = 8.0
[analysis]
settle_time = 0.5
SCENE
cat > "$S/sweep.toml" <<SPEC
scene = "short.toml"
[grid]
"gait.frequency" = [0.8, 0.9, 1.0, 1.1, 1.2, 1.3]
SPEC

t0=$(date +%s.%N)
# The helper is found as castor finds its data (here: the source tree it was built from).
env -u CASTOR_SWEEP_DASK_HELPER "$castor" sweep "$S/sweep.toml" --out "$S/out" --engine dask --scheduler "tcp://127.0.0.1:$port" > "$S/sweep.log" 2>&1 &
sweep_pid=$!
# Kill worker 1 while it is running a task (its castor has a run folder without a summary).
for _ in $(seq 600); do
  [ "$(ls "$S"/out/runs/*/summary.json 2>/dev/null | wc -l)" -ge 1 ] && break
  sleep 0.1
done
kill -9 "$worker1"
echo "dask_test: killed worker 1 (pid $worker1) after $(ls "$S"/out/runs/*/summary.json 2>/dev/null | wc -l) runs had finished"
wait "$sweep_pid" || { echo "dask_test: the sweep failed" >&2; cat "$S/sweep.log" >&2; exit 1; }
n=$(grep -c ',completed,' "$S/out/results.csv")
[ "$n" -eq 6 ] || { echo "dask_test: $n of 6 runs completed" >&2; cat "$S/out/results.csv" "$S/sweep.log" >&2; exit 1; }
grep -q "6 runs, 0 already done, 6 submitted" "$S/sweep.log"
echo "dask_test: passed in $(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN{printf "%.1f", b - a}') s, 6 of 6 runs completed with a worker killed"
