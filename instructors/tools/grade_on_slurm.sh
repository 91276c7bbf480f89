#!/usr/bin/env bash
# Grades submissions on a Slurm cluster, as one job array whose tasks each grade a contiguous
# slice of the list, and joins their reports into one.
#
# The grader's build folder must be on a file system that every node can read (a shared
# file system): grade links each submission with the objects of its build. The submissions
# must be on one too, and DIR and grade's cache (in the build folder unless --cache DIR)
# on one that every node can write.
#
#   grade_on_slurm.sh --out DIR [--tasks N] [--cpus-per-task C] [--partition P]
#                     [--grade PATH] SUBMISSION.cpp... [-- GRADE_OPTION...]
#
# writes DIR/submissions.txt (the absolute paths, one a line), submits one array of N tasks
# (default 1; never more than there are submissions) with `sbatch --wait`, and, when every
# task has written its DIR/slice-NNNN.json, joins them with `grade --merge` into
# DIR/grades.json (the report of one `grade` over the whole list), DIR/grades.csv and
# DIR/report.md. PATH is the grader (default: build/release/grade of this checkout). Each
# task runs `grade --jobs C` (C = its SLURM_CPUS_PER_TASK, else 1) on its slice, with its
# work folder on the node's local scratch (${TMPDIR:-/tmp}), and logs to
# DIR/slice-NNNN.log. GRADE_OPTIONs after `--` go to every task's grade (such as
# --build-seconds 120 --test-seconds 180, or --no-cache); --json, --csv, --work-dir and
# --jobs are this script's. grade's cache (by default grade-cache/ in its build folder,
# which all tasks share) lets a batch that is run again grade only the files that changed.
# --similarity would compare only within a slice: run it on the whole list with one
# `grade` instead.
#
# Other sbatch settings that a cluster may want (account, time limit, memory: grade allows
# each test up to 4 GiB, C of them at once) come from sbatch's input environment variables,
# such as SBATCH_ACCOUNT, SBATCH_TIMELIMIT and SBATCH_MEM_PER_CPU.
#
# Exit status 0 when every slice was graded and joined (whatever the points); 1 when not,
# with a one-line reason that names the slice and its log; 2 on a usage error.
set -euo pipefail

die() {
  echo "grade_on_slurm: $*" >&2
  exit 1
}
usage() {
  echo "grade_on_slurm: $*" >&2
  echo "usage: grade_on_slurm.sh --out DIR [--tasks N] [--cpus-per-task C] [--partition P] [--grade PATH] SUBMISSION.cpp... [-- GRADE_OPTION...]" >&2
  exit 2
}

# Task i of N grades the lines floor(i*S/N)+1 .. floor((i+1)*S/N) of the S in the list:
# contiguous slices that differ by at most one submission.
slice_first() { echo $(($1 * $3 / $2 + 1)); }
slice_last() { echo $((($1 + 1) * $3 / $2)); }

# One array task: sbatch runs a copy of this file as
#   grade_on_slurm.sh --slice DIR GRADE N [GRADE_OPTION...]
# which grades the task's slice of DIR/submissions.txt into DIR/slice-NNNN.json.
if [ "${1:-}" = --slice ]; then
  shift
  [ $# -ge 3 ] || usage "--slice needs DIR GRADE N"
  out=$1 grade=$2 tasks=$3
  shift 3
  task=${SLURM_ARRAY_TASK_ID:?not run as a Slurm array task}
  index=$(printf '%04d' "$task")
  # When the task started (seconds since the epoch), for the queue's delay beside the time
  # of submission that the submitting script printed.
  echo "slice $index: started $(date +%s.%N) on $(hostname -s), job ${SLURM_JOB_ID:-?}"
  count=$(wc -l <"$out/submissions.txt")
  first=$(slice_first "$task" "$tasks" "$count")
  last=$(slice_last "$task" "$tasks" "$count")
  mapfile -t files < <(sed -n "${first},${last}p" "$out/submissions.txt")
  [ ${#files[@]} -gt 0 ] || die "slice $index: no submissions in lines $first..$last of $out/submissions.txt"
  # Node-local scratch for the builds, removed when the task ends however it ends.
  work="${TMPDIR:-/tmp}/grade-${SLURM_JOB_ID:-$$}-$task"
  mkdir -p "$work"
  trap 'rm -rf "$work"' EXIT
  echo "slice $index: submissions $first..$last of $count: ${files[*]}"
  status=0
  "$grade" "${files[@]}" --jobs "${SLURM_CPUS_PER_TASK:-1}" --work-dir "$work" \
    --json "$out/slice-$index.json" "$@" || status=$?
  [ $status -eq 0 ] || die "slice $index: grade exited with status $status"
  echo "slice $index: finished $(date +%s.%N)"
  exit 0
fi

out="" tasks=1 cpus="" partition=""
grade="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/build/release/grade"
submissions=() options=()
while [ $# -gt 0 ]; do
  case $1 in
  --out | --tasks | --cpus-per-task | --partition | --grade)
    [ $# -ge 2 ] || usage "$1 needs a value"
    case $1 in
    --out) out=$2 ;;
    --tasks) tasks=$2 ;;
    --cpus-per-task) cpus=$2 ;;
    --partition) partition=$2 ;;
    --grade) grade=$2 ;;
    esac
    shift 2
    ;;
  --)
    shift
    options=("$@")
    break
    ;;
  -h | --help)
    sed -n '2,/^set -euo/{/^set -euo/d;s/^# \{0,1\}//;p}' "${BASH_SOURCE[0]}"
    exit 0
    ;;
  -*) usage "unknown option $1 (options for grade go after --)" ;;
  *)
    submissions+=("$1")
    shift
    ;;
  esac
done

[ -n "$out" ] || usage "--out DIR is required"
[ ${#submissions[@]} -gt 0 ] || usage "no submissions given"
[[ $tasks =~ ^[1-9][0-9]*$ ]] || usage "--tasks needs a positive number, not '$tasks'"
[ -z "$cpus" ] || [[ $cpus =~ ^[1-9][0-9]*$ ]] || usage "--cpus-per-task needs a positive number, not '$cpus'"
for option in "${options[@]}"; do
  case $option in
  --json | --json=* | --csv | --csv=* | --work-dir | --work-dir=* | --jobs | --jobs=* | --merge)
    usage "$option is set by this script, not after --"
    ;;
  esac
done
command -v sbatch >/dev/null || die "sbatch not found: run this on a Slurm login node (Debian: slurm-client)"
[ -x "$grade" ] || die "$grade: no grader there (build it: cmake --build --preset release --target grade, or give --grade PATH)"
grade=$(cd "$(dirname "$grade")" && pwd)/$(basename "$grade")
# Before the batch, not after it: a grader that cannot join the slices.
"$grade" --help 2>/dev/null | grep -q -e '--merge' || die "$grade has no --merge: rebuild it from a newer tree"

mkdir -p "$out"
out=$(cd "$out" && pwd)
: >"$out/submissions.txt.tmp"
for file in "${submissions[@]}"; do
  [ -f "$file" ] || die "$file: no such submission"
  case $file in *$'\n'*) die "$file: a newline in the name cannot go into submissions.txt" ;; esac
  echo "$(cd "$(dirname "$file")" && pwd)/$(basename "$file")" >>"$out/submissions.txt.tmp"
done
mv "$out/submissions.txt.tmp" "$out/submissions.txt"
count=${#submissions[@]}
[ "$tasks" -le "$count" ] || tasks=$count
[ "$tasks" -le 9999 ] || usage "--tasks at most 9999 (slice-NNNN)"

# Nothing of an earlier run in DIR may pass for this one's.
rm -f "$out"/slice-*.json "$out"/slice-*.log "$out/grades.json" "$out/grades.csv" "$out/report.md"

sbatch_options=(--wait "--array=0-$((tasks - 1))" --job-name=grade "--chdir=$out"
  "--output=$out/slice-%4a.log" --ntasks=1)
[ -z "$cpus" ] || sbatch_options+=("--cpus-per-task=$cpus")
[ -z "$partition" ] || sbatch_options+=("--partition=$partition")

echo "grade_on_slurm: submissions $count, array tasks $tasks; submitted $(date +%s.%N)"
status=0
# The tasks run this file: sbatch keeps a copy of it, so it need not be on a shared folder.
sbatch "${sbatch_options[@]}" "${BASH_SOURCE[0]}" --slice "$out" "$grade" "$tasks" "${options[@]}" || status=$?
echo "grade_on_slurm: the array ended $(date +%s.%N) (sbatch exit status $status)"

[ -f "$out/slice-0000.log" ] || die "sbatch exited with $status and no array task ran (see sbatch's message above)"
slices=()
for ((i = 0; i < tasks; i++)); do
  index=$(printf '%04d' "$i")
  what="slice $index (lines $(slice_first "$i" "$tasks" "$count")..$(slice_last "$i" "$tasks" "$count") of $out/submissions.txt)"
  [ -f "$out/slice-$index.log" ] || die "$what never ran: no log $out/slice-$index.log"
  [ -s "$out/slice-$index.json" ] || die "$what was not graded: see its Slurm log $out/slice-$index.log"
  slices+=("$out/slice-$index.json")
done
[ "$status" -eq 0 ] || die "sbatch exited with $status although every slice wrote its report: see $out/slice-*.log"

"$grade" --merge "${slices[@]}" --json "$out/grades.json" --csv "$out/grades.csv" >"$out/report.md" ||
  die "grade --merge failed on $out/slice-*.json"
echo "grade_on_slurm: $out/grades.json, grades.csv and report.md"
