#!/usr/bin/env bash
# Sweep benchmarks (results in benchmarks/README.md, "Sweeps"):
#   1. throughput: N runs of the 40 s alternate scene as `castor run`s one after another, against
#      `castor sweep -j 1` and `-j 2` of the same runs (target: -j 2 >= 1.8x the one-after-another);
#   2. overhead: the sweep's CPU time per run against the bare `castor run`s' (target <= 5 %);
#   3. a theory-only sweep of M gaits (Latin hypercube over the default gait's ranges), whose time
#      per run extrapolates to 10,000 gaits (target: under 3 minutes on 2 cores), with the sweep file's
#      [set] (theory.max_dt).
# Usage: benchmarks/sweep_bench.sh [CASTOR] [N] [M]   (defaults build/default/tools/castor 8 200)
# Prints the load (uptime) before and after: on a shared machine, wall times are only comparable
# within one run of this script, and CPU times (user + sys, children included) are the robust figure.
set -euo pipefail
cd "$(dirname "$0")/.."
castor=$(realpath "${1:-build/default/tools/castor}")
n=${2:-8}
m=${3:-200}
W=$(mktemp -d /tmp/castor_sweep_bench.XXXXXX)
trap 'rm -rf "$W"' EXIT
freqs=$(awk -v n="$n" 'BEGIN{for(i=0;i<n;i++) printf "%s%.3f", (i?", ":""), 0.8+0.4*i/(n>1?n-1:1)}')
cat > "$W/throughput.toml" <<SPEC
scene = "$PWD/scenes/alternate.toml"
[grid]
"gait.frequency" = [$freqs]
SPEC
sed -e 's|^scene = .*|scene = "'"$PWD"'/scenes/alternate.toml"|' -e 's|^simulators = .*|simulators = "theory"|' \
    -e "s|^count = .*|count = $m|" sweeps/default_gait.toml > "$W/theory.toml"

measure() {  # label, command...: prints "label wall user+sys"
  local label=$1; shift
  /usr/bin/time -f "%e %U %S" -o "$W/t" "$@" > /dev/null 2>&1
  read -r wall user sys < "$W/t"
  echo "$label $wall $(awk -v u="$user" -v s="$sys" 'BEGIN{print u + s}')"
}
echo "load before: $(uptime)"
"$castor" sweep "$W/throughput.toml" --out "$W/plan" --plan 2>/dev/null | cut -f2 | sed "s|^castor |'$castor' |" > "$W/runs.sh"
measure "one_after_another" bash "$W/runs.sh" | tee "$W/seq"
measure "sweep_j1" "$castor" sweep "$W/throughput.toml" --out "$W/j1" -j 1 | tee "$W/j1t"
measure "sweep_j2" "$castor" sweep "$W/throughput.toml" --out "$W/j2" -j 2 | tee "$W/j2t"
measure "theory_sweep_j2" "$castor" sweep "$W/theory.toml" --out "$W/th" -j 2 | tee "$W/tht"
echo "load after: $(uptime)"
awk -v n="$n" -v m="$m" '
  FNR == 1 { wall[FILENAME] = $2; cpu[FILENAME] = $3 }
  END {
    s = ARGV[1]; j1 = ARGV[2]; j2 = ARGV[3]; th = ARGV[4]
    printf "runs: %d; one after another %.2f s wall, %.3f s CPU/run\n", n, wall[s], cpu[s] / n
    printf "sweep -j 1: %.2f s wall, %.3f s CPU/run: overhead %+.1f %% CPU, %+.1f %% wall\n", wall[j1], cpu[j1] / n, 100 * (cpu[j1] / cpu[s] - 1), 100 * (wall[j1] / wall[s] - 1)
    printf "sweep -j 2: %.2f s wall: %.2fx the one-after-another throughput\n", wall[j2], wall[s] / wall[j2]
    printf "theory-only sweep of %d gaits, -j 2: %.1f s wall, %.3f s CPU/run -> 10,000 gaits: %.0f s wall, %.0f s on 2 idle cores\n", m, wall[th], cpu[th] / m, wall[th] / m * 10000, cpu[th] / m * 10000 / 2
  }' "$W/seq" "$W/j1t" "$W/j2t" "$W/tht"
