#!/usr/bin/env bash
# cmake/git_commit.cmake on a scratch repository: "-dirty" and the list of
# untracked files when a source folder holds a file git does not track (a new
# optimizer not yet committed); clean otherwise, and ignored files and files
# outside the source folders do not count.
#   git_commit_provenance.sh SOURCE_DIR
set -euo pipefail
script=$1/cmake/git_commit.cmake
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
git init -q repo && cd repo
git config user.email t@example.invalid && git config user.name t
mkdir optimizers && echo "int a;" > optimizers/a.cpp && echo "*.tmp" > .gitignore
git add -A && git commit -q -m one
header() { cmake -DSRC="$tmp/repo" -DOUT="$tmp/out.hpp" -P "$script" && cat "$tmp/out.hpp"; }
expect() {  # expect DESCRIPTION DIRTY(yes|no) UNTRACKED
  local h; h=$(header)
  local commit untracked
  commit=$(sed -n 's/^#define MHBENCH_GIT_COMMIT "\(.*\)"$/\1/p' <<<"$h")
  untracked=$(sed -n 's/^#define MHBENCH_UNTRACKED_SOURCES "\(.*\)"$/\1/p' <<<"$h")
  local dirty=no
  [[ "$commit" == *-dirty ]] && dirty=yes
  [ "$dirty" = "$2" ] || { echo "FAIL $1: git_commit '$commit', expected dirty=$2" >&2; exit 1; }
  [ "$untracked" = "$3" ] || { echo "FAIL $1: untracked '$untracked', expected '$3'" >&2; exit 1; }
  echo "ok   $1: $commit [$untracked]"
}
expect "clean tree" no ""
echo "x" > notes.txt
expect "untracked file outside the source folders" no ""
echo "x" > optimizers/scratch.tmp
expect "ignored file in a source folder" no ""
echo "int b;" > optimizers/my_opt.cpp
expect "new optimizer not committed" yes 'optimizers/my_opt.cpp\n'
git add optimizers/my_opt.cpp
expect "staged, not committed" yes ""
