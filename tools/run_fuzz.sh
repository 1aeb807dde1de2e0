#!/usr/bin/env bash
# Builds the libFuzzer targets (the `fuzz` preset: clang, ASan + UBSan, coverage) and runs each for
# a bounded time, seeded with the shipped scenes and URDF and the bad-input corpus.
#   tools/run_fuzz.sh [SECONDS_PER_TARGET]     (default 60)
# libFuzzer's random seed is fixed (FUZZ_SEED, default 1) so that a run's first inputs are the same
# on every machine; set FUZZ_SEED=0 for a fresh random seed when hunting for new bugs.
# The growing corpus is kept in build/fuzz/run/corpus_<target> between runs. A crash, leak,
# sanitizer report or hang (10 s per input) stops that target and leaves the input in
# build/fuzz/run/artifacts/; then reproduce it with
#   build/fuzz/tests/fuzz/fuzz_<target> build/fuzz/run/artifacts/<file>
# and keep it as a regression case in tests/corpus (see tests/corpus/README.md).
# Exits non-zero if any target found something.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
seed=${FUZZ_SEED:-1}

tools/install_deps.sh
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j 2

run=build/fuzz/run
rm -rf "$run/seeds" && mkdir -p "$run/seeds/scene" "$run/seeds/urdf" "$run/seeds/sweep_spec" "$run/artifacts"

# Seeds. The targets resolve paths against tests/corpus/scenes and tests/corpus/urdf (so a kept
# crasher behaves the same when `castor run` reads it from there): rewrite the shipped files'
# relative paths for those folders.
for f in scenes/*.toml; do
  sed -e 's|^extends = "\([^"/]*\)"|extends = "../../../scenes/\1"|' \
      -e 's|^urdf = "\.\./meshes/|urdf = "../../../meshes/|' "$f" > "$run/seeds/scene/shipped_$(basename "$f")"
done
# The beaver with numeric link volumes too: each buoyancy mesh costs a slow assimp load (most of
# the time per input under the sanitizers), and most of the parser is reached without them.
sed -e 's|^volume = "mesh"|volume = 0.0004\ncentre_of_buoyancy = [0.0, 0.0, -0.01]|' "$run/seeds/scene/shipped_beaver.toml" \
  > "$run/seeds/scene/shipped_beaver_numeric_volumes.toml"
cp tests/corpus/scenes/*.toml "$run/seeds/scene/"
printf '#set gait.frequency=1.2\n#set body.tow_force=[1.0, 0.0, 0.0]\n#set robot.fixed_base=true\nextends = "../../../scenes/beaver.toml"\n' \
  > "$run/seeds/scene/with_overrides.toml"
sed -e 's|filename="\([^"/]*\)"|filename="../../../meshes/\1"|' meshes/beaver.urdf > "$run/seeds/urdf/shipped_beaver.urdf"
cp tests/corpus/urdf/*.urdf "$run/seeds/urdf/"
# Sweep files resolve their scene against tests/corpus/sweeps; the shipped ones, made short (a
# small grid) so that validating their first and last runs stays quick.
for f in sweeps/*.toml; do
  sed -e 's|^scene = "\.\./scenes/|scene = "../../../scenes/|' -e 's|^count = [0-9]*|count = 4|' "$f" \
    > "$run/seeds/sweep_spec/shipped_$(basename "$f")"
done
cp tests/corpus/sweeps/*.toml "$run/seeds/sweep_spec/"

# A known leak inside urdfdom, documented there; anything else is ours.
export LSAN_OPTIONS="suppressions=$PWD/tests/reliability/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
status=0
for target in scene urdf sweep_spec; do
  corpus="$run/corpus_$target"
  mkdir -p "$corpus"
  echo "== fuzz_$target for $secs s, seed $seed (corpus $corpus)" >&2
  if ! build/fuzz/tests/fuzz/fuzz_$target "$corpus" "$run/seeds/$target" -seed="$seed" \
      -dict="tests/fuzz/$target.dict" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
      -max_len=16384 -print_final_stats=1 -artifact_prefix="$run/artifacts/$target-" \
      2> "$run/fuzz_$target.log"; then
    status=1
    echo "fuzz_$target FOUND A PROBLEM; log: $run/fuzz_$target.log" >&2
    # The report (from the first sanitizer or libFuzzer error line) and the input itself, so that
    # a CI log alone is enough to reproduce it: base64 -d > crash; fuzz_<target> crash.
    sed -n '/^==[0-9]*== *\(ERROR\|WARNING\)\|^==[0-9]*== *libFuzzer\|deadly signal\|^=* *Timeout\|out-of-memory/,$p' \
      "$run/fuzz_$target.log" | head -n 80 >&2
    for f in "$run/artifacts/$target-"*; do
      [ -f "$f" ] || continue
      echo "-- $f ($(wc -c < "$f") bytes), base64:" >&2
      base64 -w 100 "$f" | head -n 200 >&2
    done
  fi
  grep -E "^stat::(number_of_executed_units|peak_rss_mb|new_units_added)|^#[0-9]+ *DONE" "$run/fuzz_$target.log" >&2 || true
done
exit $status
