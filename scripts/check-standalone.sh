#!/usr/bin/env bash
# Fails when a tracked file refers outside the repository: a relative path into a sibling
# "shared" folder beside the checkout, or an absolute path into the directory that holds the
# checkout. Users get the repository alone, so such a reference breaks for them.
# Usage: scripts/check-standalone.sh [REPO_ROOT]   (default: the repository of this script)
# Exit 0 when clean, 1 with one line per offending file:line otherwise.
set -euo pipefail
root=$(cd "${1:-$(dirname "$0")/..}" && pwd)
cd "$root"

# Fixed strings, assembled so that this file does not match itself.
patterns=("..""/shared")
parent=$(dirname "$root")
[[ "$parent" == "/" ]] || patterns+=("$parent/")

args=()
for p in "${patterns[@]}"; do args+=(-e "$p"); done
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  hits=$(git grep -nIF "${args[@]}" -- . || true)
else  # an exported tree without git: every regular file
  hits=$(grep -rnIF "${args[@]}" --exclude-dir=build --exclude-dir=results . | sed 's|^\./||' || true)
fi
if [[ -n "$hits" ]]; then
  echo "check-standalone: tracked files refer outside the repository (${patterns[*]}):" >&2
  echo "$hits" | cut -c1-200 >&2
  exit 1
fi
echo "check-standalone: no tracked file refers outside $root"
