#!/usr/bin/env bash
# Tests scripts/check-standalone.sh on throwaway repositories: a clean tree passes; a reference
# into a sibling shared folder, or an absolute path into the folder holding the checkout, fails
# with the file and line named; the same holds for a tree without git.
set -euo pipefail
check=${1:?usage: check_standalone_test.sh PATH/TO/check-standalone.sh}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

make_repo() {  # make_repo DIR: a git repository with one clean tracked file
  mkdir -p "$1"
  git -C "$1" init -q
  printf 'see docs/experiments.md\nrelative ../other is fine\n' >"$1/README.md"
  git -C "$1" add README.md
}

repo="$work/holder/repo"
make_repo "$repo"
"$check" "$repo" >/dev/null 2>&1 || fail "a clean repository was rejected"

sibling=".."/shared/paper.md
printf 'line one\nread %s here\n' "$sibling" >"$repo/notes.md"
git -C "$repo" add notes.md
if out=$("$check" "$repo" 2>&1); then fail "a reference to the sibling shared folder passed"; fi
grep -q "notes.md:2:" <<<"$out" || fail "the message does not name notes.md:2: $out"
git -C "$repo" rm -q --cached notes.md && rm "$repo/notes.md"

printf 'data at %s\n' "$work/holder/elsewhere/file.txt" >"$repo/abs.txt"
git -C "$repo" add abs.txt
if out=$("$check" "$repo" 2>&1); then fail "an absolute path into the holding folder passed"; fi
grep -q "abs.txt:1:" <<<"$out" || fail "the message does not name abs.txt:1: $out"

# An untracked file is not the check's business in a git checkout.
git -C "$repo" rm -q --cached abs.txt
"$check" "$repo" >/dev/null 2>&1 || fail "an untracked file was reported"

# Without git every file counts.
plain="$work/holder2/tree"
mkdir -p "$plain"
printf 'x %s\n' "$sibling" >"$plain/a.txt"
if out=$("$check" "$plain" 2>&1); then fail "a tree without git passed with a bad reference"; fi
grep -q "a.txt:1:" <<<"$out" || fail "the message does not name a.txt:1: $out"
echo "check_standalone_test: all cases behave"
