#!/usr/bin/env bash
# Installs the Debian 12 packages castor needs to build, test, render and benchmark.
# Idempotent and quiet; exits non-zero with a message naming what failed.
#   tools/install_deps.sh          the packages every build needs
#   tools/install_deps.sh --cfd    and OpenFOAM (castor cfd and its tests; tools/run_tests.sh asks for it)
set -euo pipefail
cfd=0
case "${1:-}" in
  "") ;;
  --cfd) cfd=1 ;;
  *) echo "usage: tools/install_deps.sh [--cfd]" >&2; exit 2 ;;
esac

packages=(
  build-essential cmake ninja-build pkg-config git
  libbullet-dev libbullet-extras-dev      # reference simulator (Featherstone btMultiBody)
  libeigen3-dev                           # linear algebra (theory, force laws)
  liburdfdom-dev                          # robot description
  libtomlplusplus-dev                     # scene files
  libcli11-dev                            # command line
  nlohmann-json3-dev                      # summary.json
  libssl-dev                              # SHA-256 of a run's files in summary.json (libcrypto)
  libassimp-dev                           # meshes
  libosmesa6-dev libgl-dev                # off-screen rendering
  libegl-dev libegl-mesa0                 # off-screen rendering through EGL (surfaceless platform)
  libfreetype-dev fonts-dejavu-core       # heads-up overlay text
  libmeshoptimizer-dev                    # lighter display copies of the meshes
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg   # H.264 video
  libgtest-dev libgmock-dev googletest    # tests
  libbenchmark-dev                        # benchmarks
  libmujoco-dev                           # benchmark comparison
  python3-matplotlib python3-numpy        # figures (tools/plot_run.py, run with /usr/bin/python3)
  clang libclang-rt-14-dev                # libFuzzer targets (tools/run_fuzz.sh, the fuzz preset)
  clang-format                            # tools/check_format.sh (.clang-format)
  slurm-wlm munge                         # castor sweep --engine slurm (and its test: a one-node Slurm on 127.0.0.1)
  python3-distributed python3-dask        # castor sweep --engine dask (tools/sweep_dask.py, and its test)
  pybind11-dev python3-pybind11 python3-dev python3-pytest   # the Python module (python/) and its tests
  python3-venv python3-pip python3-setuptools python3-wheel dpkg-dev   # pip install . and the Debian package (cpack, dpkg-shlibdeps)
  libglfw3-dev xvfb xauth xdotool         # castor view's window (GLFW), tested under Xvfb (xdotool: keys and mouse)
)

# castor cfd (docs/cfd.md): OpenFOAM v1912, about 100 MB; the main job does not need it.
if [ "$cfd" -eq 1 ]; then
  packages+=(openfoam)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

echo "castor: installing ${#missing[@]} Debian packages: ${missing[*]}" >&2
log=$(mktemp)
if ! $SUDO apt-get update -qq >"$log" 2>&1; then
  echo "castor: 'apt-get update' failed:" >&2; tail -n 20 "$log" >&2; exit 1
fi
if ! DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >"$log" 2>&1; then
  echo "castor: 'apt-get install' failed:" >&2; tail -n 20 "$log" >&2; exit 1
fi
rm -f "$log"
