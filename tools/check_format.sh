#!/bin/sh
# Checks that the C++ sources are formatted as .clang-format says (clang-format 14, Debian 12).
# Exit 0 if they are; 1 with the files and the first differences if not. To format:
#   git ls-files '*.cpp' '*.hpp' | grep -v '^tests/corpus/' | xargs clang-format -i
set -eu
cd "$(dirname "$0")/.."
if ! command -v clang-format >/dev/null 2>&1; then
  echo "check_format.sh: clang-format is not installed (apt-get install clang-format; tools/install_deps.sh does)" >&2
  exit 2
fi
bad=0
for f in $(git ls-files '*.cpp' '*.hpp' | grep -v '^tests/corpus/'); do
  if ! clang-format --style=file "$f" | cmp -s "$f" -; then
    echo "not formatted: $f" >&2
    clang-format --style=file "$f" | diff -u "$f" - | head -20 >&2 || true
    bad=1
  fi
done
[ "$bad" = 0 ] && echo "check_format.sh: every C++ source is formatted as .clang-format says"
exit "$bad"
