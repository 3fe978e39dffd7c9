#!/usr/bin/env bash
# Regenerates the Python lock tests/requirements.txt from tests/requirements.in:
# every transitive package pinned, with the sha256 hash of every distribution file
# of that version (all platforms), resolved for Python >= 3.11 on any OS
# (`uv pip compile --universal`). scripts/setup.sh then installs it with
# `pip install --require-hashes`.
#
#   scripts/lock_python.sh            # after editing tests/requirements.in
#   scripts/lock_python.sh --upgrade  # also move unpinned transitive packages to their newest versions
#
# Without --upgrade, versions already in the lock are kept where they still fit, so a
# new direct requirement changes only what it needs. The tool (uv, a pinned version,
# itself hash-checked: tests/requirements-tools.txt) is installed under build/lock-tools.
set -euo pipefail
cd "$(dirname "$0")/.."

TOOLS=build/lock-tools
if [ ! -x "$TOOLS/bin/uv" ]; then
  python3 -m venv "$TOOLS"
  "$TOOLS/bin/python" -m pip install -q --require-hashes -r tests/requirements-tools.txt
fi

args=()
[ "${1:-}" = "--upgrade" ] && args+=(--upgrade)

"$TOOLS/bin/uv" pip compile tests/requirements.in \
  --universal --python-version 3.11 --generate-hashes \
  --custom-compile-command "scripts/lock_python.sh" \
  --output-file tests/requirements.txt "${args[@]}" >/dev/null
echo "lock_python: wrote tests/requirements.txt; run scripts/setup.sh to install it into .venv"
