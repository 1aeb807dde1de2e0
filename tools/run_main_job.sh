#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: installs the packages, builds castor and runs both
# paper scenes (alternate and synchronous swimming), leaving in out/<scene>/ the data, the
# summary, the figures, the video and the printed comparison table.
# Usage: tools/run_main_job.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out}"
tools/install_deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)" --target castor
for scene in alternate synchronous; do
  echo "== scenes/${scene}.toml -> ${out}/${scene}"
  # The video and a still of the periodic state beside it (video_t20.00s.png).
  build/default/tools/castor run "scenes/${scene}.toml" --out "${out}/${scene}" --video --still 20
  /usr/bin/python3 tools/plot_run.py "${out}/${scene}"
  # Every file in the folder is this run's, whole (sizes and SHA-256 in summary.json).
  build/default/tools/castor check "${out}/${scene}"
done
