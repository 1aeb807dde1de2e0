#!/usr/bin/env bash
# Tests castor as its users install it, from a build tree that is already built (CI: the default
# preset's, after its tests), each install into a scratch folder and used from another folder:
#   1. the Debian package (cpack from the build tree): at most 30 MB installed, no static
#      library, no debug info; unpacked into a scratch root, its castor runs `castor scenes` and
#      `castor validate`, its Python module a shipped scene, its CMake package builds
#      tools/examples/own_world, all reading the package's own data, and its castor runs a
#      Dask sweep (a scheduler and a worker on 127.0.0.1) with the package's sweep_dask.py;
#   2. `pip install --no-build-isolation .` into a venv made with --system-site-packages, reusing
#      the build tree (CASTOR_CMAKE_BUILD_DIR): the venv's castor validates and runs the Dask
#      sweep, and its python runs a shipped scene.
# Usage: tools/test_packages.sh [BUILD_DIR]   (default build/default). Prints each step's time.
set -euo pipefail
cd "$(dirname "$0")/.."
source_dir="$(pwd)"
build="$(cd "${1:-build/default}" && pwd)"
scratch="$(mktemp -d "${TMPDIR:-/tmp}/castor-packages.XXXXXX")"
dask_pids=()  # a Dask scheduler and worker of dask_check, stopped by their pids
stop_dask() {
  for pid in "${dask_pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${dask_pids[@]}"; do
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  dask_pids=()
}
trap 'stop_dask; rm -rf "$scratch"' EXIT
elsewhere="$scratch/elsewhere"  # neither the checkout nor the install
mkdir -p "$elsewhere"
max_installed_kib=$((30 * 1024))
step_start=0
step() { step_start=$(date +%s%N); echo "-- $*" >&2; }
took() { local ms=$((($(date +%s%N) - step_start) / 1000000)); printf -- '-- %s: %d.%01d s\n' "$1" $((ms / 1000)) $((ms % 1000 / 100)) >&2; }
fail() { echo "test_packages: $*" >&2; exit 1; }

# A short run of a shipped scene, found by name through the installed module.
python_check='
import os, sys, castor
prefix = sys.argv[1]
p = castor.scene_path("alternate")
assert p.startswith(prefix + "/"), (p, prefix)
assert os.path.realpath(castor.__file__).startswith(os.path.realpath(prefix) + "/"), castor.__file__
assert "alternate" in castor.scenes() and castor.data_dir().startswith(prefix + "/")
sim = castor.Simulation(castor.load_scene("alternate", set={"simulation.duration": 1.0, "analysis.settle_time": 0.5}))
rec = sim.run()
assert sim.status == "completed" and abs(rec["t"][-1] - 1.0) < 1e-9 and len(rec["theory_roll"]) == len(rec["t"])
from castor.env import SwimEnv
env = SwimEnv(episode_s=0.1)
obs, info = env.reset(seed=1)
print("python: %s ran %d samples; SwimEnv observation %d values" % (p, len(rec["t"]), obs.size))
'

check_castor() {  # PREFIX CASTOR: the installed command, from another folder
  local prefix="$1" castor="$2"
  (cd "$elsewhere" && "$castor" scenes) >"$scratch/scenes.txt" || fail "$castor scenes failed"
  grep -q "in $prefix/share/castor/scenes:" "$scratch/scenes.txt" || fail "castor scenes did not list $prefix's scenes: $(cat "$scratch/scenes.txt")"
  grep -q "^  alternate " "$scratch/scenes.txt" || fail "castor scenes does not list alternate"
  (cd "$elsewhere" && "$castor" validate --out "$elsewhere/validation" >"$scratch/validate.txt" 2>&1) ||
    { cat "$scratch/validate.txt" >&2; fail "$castor validate failed from $elsewhere"; }
  grep -q "| foot_normal_force |" "$scratch/validate.txt" || fail "castor validate printed no table"
  echo "castor validate from $elsewhere: $(tail -n 1 "$scratch/validate.txt")" >&2
}

dask_check() {  # PREFIX CASTOR: castor sweep --engine dask from another folder runs the install's sweep_dask.py
  local prefix="$1" castor="$2" port=$((20000 + RANDOM % 20000)) d="$scratch/dask"
  rm -rf "$d" && mkdir -p "$d"
  dask scheduler --host 127.0.0.1 --port "$port" --no-dashboard >"$d/scheduler.log" 2>&1 &
  dask_pids+=($!)
  for _ in $(seq 150); do grep -q "Scheduler at" "$d/scheduler.log" && break; sleep 0.2; done
  dask worker "tcp://127.0.0.1:$port" --host 127.0.0.1 --nworkers 1 --nthreads 1 --no-nanny --no-dashboard \
    --local-directory "$d/worker" >"$d/worker.log" 2>&1 &
  dask_pids+=($!)
  for _ in $(seq 150); do grep -q "Starting established connection" "$d/worker.log" && break; sleep 0.2; done
  printf 'extends = "%s"\n[simulation]\nduration = 2.0\n[analysis]\nsettle_time = 0.5\n' \
    "$prefix/share/castor/scenes/alternate.toml" >"$d/short.toml"
  printf 'scene = "short.toml"\n[grid]\n"gait.frequency" = [0.9, 1.1]\n' >"$d/sweep.toml"
  (cd "$elsewhere" && env -u CASTOR_SWEEP_DASK_HELPER "$castor" sweep "$d/sweep.toml" --out "$d/out" --engine dask \
    --scheduler "tcp://127.0.0.1:$port" >"$d/sweep.log" 2>&1) || { cat "$d/sweep.log" >&2; fail "$castor sweep --engine dask failed"; }
  stop_dask
  [ "$(grep -c ',completed,' "$d/out/results.csv")" -eq 2 ] || { cat "$d/sweep.log" >&2; fail "the Dask sweep did not complete its 2 runs"; }
  echo "castor sweep --engine dask from $elsewhere: 2 of 2 runs completed" >&2
}

# ---- 1. the Debian package --------------------------------------------------------------------
step "Debian package (cpack from $build)"
rm -rf "$build/package"
cpack --config "$build/CPackConfig.cmake" -B "$build/package" >"$scratch/cpack.log" 2>&1 || { cat "$scratch/cpack.log" >&2; fail "cpack failed"; }
deb=$(ls "$build"/package/castor_*.deb)
took "cpack"
installed_kib=$(dpkg-deb -f "$deb" Installed-Size)
echo "$(basename "$deb"): $(du -k "$deb" | cut -f1) KiB, installed $installed_kib KiB; Depends: $(dpkg-deb -f "$deb" Depends)" >&2
[ "$installed_kib" -le "$max_installed_kib" ] || fail "the package installs $installed_kib KiB, more than $max_installed_kib"
dpkg-deb -c "$deb" >"$scratch/contents.txt"
if grep -E '\.a$' "$scratch/contents.txt"; then fail "the package holds static libraries"; fi
for f in usr/bin/castor usr/lib/castor/libcastor_render.so usr/share/castor/sweep_dask.py usr/share/castor/scenes/alternate.toml usr/share/castor/meshes/beaver.urdf \
         usr/share/castor/data/validation/flat_plate_normal_force.csv usr/share/castor/docs/physics.md usr/share/castor/README.md \
         usr/lib/cmake/castor/castorConfig.cmake usr/include/castor/reference/swimmer.hpp; do
  grep -q " \./$f\$" "$scratch/contents.txt" || fail "the package has no /$f"
done
grep -Eq ' \./usr/lib/python3/dist-packages/castor/_castor\.cpython-[0-9]+-[^/]*\.so$' "$scratch/contents.txt" ||
  fail "the package has no Python module in /usr/lib/python3/dist-packages/castor"
grep -Eq ' \./usr/lib/libcastor_bullet\.so\.[0-9.]+$' "$scratch/contents.txt" || fail "the package has no shared libcastor_bullet"

step "Debian package unpacked into $scratch/root, used from $elsewhere"
dpkg-deb -x "$deb" "$scratch/root"
root="$scratch/root/usr"
while IFS= read -r -d '' elf; do
  if readelf -S "$elf" 2>/dev/null | grep -q '\.debug_info'; then fail "$elf keeps its debug info"; fi
done < <(find "$root" -type f \( -name '*.so*' -o -path '*/bin/*' \) -print0)
check_castor "$root" "$root/bin/castor"
dask_check "$root" "$root/bin/castor"
(cd "$elsewhere" && env -u PYTHONPATH PYTHONPATH="$root/lib/python3/dist-packages" /usr/bin/python3 -c "$python_check" "$root") ||
  fail "the packaged Python module failed"
cmake -S "$source_dir/tools/examples/own_world" -B "$scratch/own_world" -DCMAKE_PREFIX_PATH="$root" -DCMAKE_BUILD_TYPE=Release \
  >"$scratch/own_world.log" 2>&1 && cmake --build "$scratch/own_world" >>"$scratch/own_world.log" 2>&1 ||
  { cat "$scratch/own_world.log" >&2; fail "own_world does not build against the package's CMake package"; }
(cd "$elsewhere" && "$scratch/own_world/own_world" "$root/share/castor/scenes/alternate.toml") >"$scratch/own_world.out" ||
  { cat "$scratch/own_world.out" >&2; fail "own_world built against the package failed"; }
ldd "$scratch/own_world/own_world" >"$scratch/own_world.ldd"
grep -q "$root/lib/libcastor_bullet.so" "$scratch/own_world.ldd" || fail "own_world did not link the package's libcastor_bullet.so"
took "the unpacked package"

# ---- 2. pip into a venv -----------------------------------------------------------------------
step "pip install --no-build-isolation . into a venv (--system-site-packages), reusing $build"
/usr/bin/python3 -m venv --system-site-packages "$scratch/venv"
# --no-index: numpy comes from Debian through --system-site-packages, and nothing is downloaded.
CASTOR_CMAKE_BUILD_DIR="$build" PIP_DISABLE_PIP_VERSION_CHECK=1 "$scratch/venv/bin/pip" install --no-build-isolation --no-index \
  --no-input --quiet "$source_dir" \
  >"$scratch/pip.log" 2>&1 || { cat "$scratch/pip.log" >&2; fail "pip install failed"; }
took "pip install"
venv="$(cd "$scratch/venv" && pwd)"
[ -x "$venv/bin/castor" ] || fail "the venv has no bin/castor"
check_castor "$venv" "$venv/bin/castor"
dask_check "$venv" "$venv/bin/castor"
(cd "$elsewhere" && env -u PYTHONPATH "$venv/bin/python" -c "$python_check" "$venv") || fail "the venv's Python module failed"
PIP_DISABLE_PIP_VERSION_CHECK=1 "$scratch/venv/bin/pip" uninstall --yes --quiet castor >/dev/null 2>&1 || fail "pip uninstall failed"
[ ! -e "$venv/bin/castor" ] && [ -z "$(find "$venv/share/castor" "$venv/lib/castor" -type f 2>/dev/null)" ] ||
  fail "pip uninstall left castor's files in the venv"
took "the venv"
echo "test_packages: the Debian package and the pip install both work from $elsewhere" >&2
