#!/usr/bin/env bash
# The ctest test Slurm.GradesAsOneProcessDoes (label slurm):
#
#   grade_on_slurm_test.sh GRADE SUBMISSIONS_DIR
#
# starts a single-node Slurm cluster in a fresh temporary folder (local_cluster.sh), grades
# a few submissions with known grades (SUBMISSIONS_DIR: where the build makes them) through
# instructors/tools/grade_on_slurm.sh in an array of 2 tasks, grades the same files in one process of GRADE, and requires the two
# JSON reports to be the same bytes (the report holds no timings). The daemons are stopped
# however the test ends; the folder stays when it fails, for a look at the Slurm logs.
set -euo pipefail
[ $# -eq 2 ] || {
  echo "usage: $0 GRADE SUBMISSIONS_DIR" >&2
  exit 2
}
grade=$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../../.." && pwd)
submissions_dir=$2
submissions=(
  "$submissions_dir/correct_minimal_style.cpp"
  "$submissions_dir/fault_1b_transposed_kernel.cpp"
  "$submissions_dir/fault_2b_farther_first.cpp"
  "$submissions_dir/fault_nocompile_signature.cpp"
)
# Small limits, the same for both runs: these submissions need a fraction of them. No
# cache: each run grades every file itself (the second would else read what the first
# stored, and an earlier test's records would stand in for both).
limits=(--build-seconds 30 --test-seconds 60 --no-cache)

tmp=$(mktemp -d "${TMPDIR:-/tmp}/cglib-slurm.XXXXXX")
chmod 755 "$tmp" # munged's rule for the folders above its socket
passed=false
finish() {
  "$here/local_cluster.sh" stop "$tmp/cluster" || true
  if $passed; then
    rm -rf "$tmp"
  else
    echo "grade_on_slurm_test: FAILED; the cluster's and the runs' files are in $tmp" >&2
  fi
}
trap finish EXIT

"$here/local_cluster.sh" start "$tmp/cluster"
export SLURM_CONF=$tmp/cluster/slurm.conf

echo "== through Slurm, 2 array tasks"
"$repo/instructors/tools/grade_on_slurm.sh" --out "$tmp/slurm" --tasks 2 --grade "$grade" \
  "${submissions[@]}" -- "${limits[@]}"
for log in "$tmp"/slurm/slice-*.log; do
  echo "--- $log"
  cat "$log"
done

echo "== in one process"
"$grade" "${submissions[@]}" --json "$tmp/one.json" --work-dir "$tmp/one-work" "${limits[@]}" >"$tmp/one.md"

if ! diff -u --label one.json --label slurm/grades.json "$tmp/one.json" "$tmp/slurm/grades.json"; then
  echo "grade_on_slurm_test: the report through Slurm differs from the one of one process (diff above)" >&2
  exit 1
fi
echo "grade_on_slurm_test: $tmp/slurm/grades.json and one.json are the same bytes"
passed=true
