#!/usr/bin/env bash
# Mutation check of the measure tests (issue 10, "a suite that catches a wrong measure").
#
# What it does. Each tests/mutation/faults/*.patch plants one fault in the library: a branch
# dropped at a singular point, one locked range shrunk by 0.05 rad, an IK seed skipped, a
# Jacobian sign flipped (the comment on the planted line says which). The library itself has
# no fault switch: the faults exist only in these patches. The script
#   1. copies the working tree's tracked and untracked-not-ignored files
#      (`git ls-files -co --exclude-standard`, never a build directory) to WORK/baseline/src,
#      and checks that every patch applies to it exactly (`patch -p1 --fuzz=0`); a patch that
#      does not is an error (exit 2): the library moved under it, regenerate it (see below);
#   2. configures WORK/baseline/build with the unit tests only (Release, warnings are errors;
#      tools, examples, benchmarks, fuzzers, precompiled shapes, packaging tests off) and builds
#      the measure-related test executables: the measure_tests and core_tests groups,
#      support_test and every executable of tests/measure/ and tests/kinematics/;
#   3. runs their tests with ctest (the baseline: all must pass; skipped with --skip-baseline);
#   4. per fault: restores WORK/baseline from an unpatched copy of source and build taken after
#      step 2 (`cp -a`, so that the timestamps say the build is up to date), applies the patch,
#      rebuilds (ninja recompiles exactly what includes the patched header) and runs ctest.
#
# Usage: tests/mutation/run.sh [--jobs N] [--keep] [--skip-baseline] [--work-dir DIR]
#                              [--only NAME]... [--reuse-baseline]
#   --jobs N          parallel compile jobs and ctest jobs (default 2)
#   --keep            keep WORK, with each fault's tree in WORK/<fault> (default: WORK is
#                     removed when every fault was caught)
#   --skip-baseline   do not run the unpatched tests (the unpatched build is still made)
#   --work-dir DIR    where the copies go (default: a new directory under ${TMPDIR:-/tmp})
#   --only NAME       run only fault NAME (its patch's file name without .patch); repeatable
#   --reuse-baseline  keep WORK/baseline from an earlier run with --keep (its source snapshot
#                     and build) instead of copying the working tree again
#
# How long. The unpatched build is a fresh Release build of those executables (the unity
# executable measure_tests dominates): 15 minutes on 2 cores shared with other builds. Each
# fault then rebuilds what includes its header (measure_tests and one or two more: 6–12
# minutes; the Jacobian fault everything: 16) and runs its tests (under a minute): a full run
# took 60 minutes on that loaded machine. Run it with `nice` on a shared machine.
#
# How to read the output. One line per step while it runs, then a table:
#   fault                  caught  build   failed  seconds  first failing tests
#   baseline               -       ok      0       600
#   drop_branch            yes     ok      3       420      BranchProbe.Finds...; ...
# "caught" is yes when at least one test failed; "failed" counts the failing tests; "seconds"
# is build plus tests. A build failure is build=FAILED and caught=no: a fault that does not
# compile proves nothing, fix its patch. The baseline must have 0 failures. Every failing test
# of each fault is listed in WORK/<name>.failed, the ctest output is WORK/<name>.ctest.log and
# the build log WORK/<name>.build.log (kept when something went wrong or with --keep).
# Exit status: 0 every fault caught and the baseline clean; 1 a fault not caught, a build
# failure or a failing baseline; 2 a usage error or a patch that does not apply.
#
# A patch is a unified diff against the current tree. To change or regenerate one: copy the
# file, plant the fault, `diff -u --label a/PATH --label b/PATH PATH PLANTED > faults/X.patch`.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(git -C "$here" rev-parse --show-toplevel)"
jobs=2
keep=0
baseline=1
reuse=0
work=""
only=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --jobs) jobs="${2:?--jobs needs a number}"; shift 2 ;;
    --keep) keep=1; shift ;;
    --skip-baseline) baseline=0; shift ;;
    --reuse-baseline) reuse=1; shift ;;
    --work-dir) work="${2:?--work-dir needs a directory}"; shift 2 ;;
    --only) only+=("${2:?--only needs a fault name}"); shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "${BASH_SOURCE[0]}" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "run.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "run.sh: --jobs wants a positive integer" >&2; exit 2; }

faults=()
for p in "$here"/faults/*.patch; do
  name="$(basename "$p" .patch)"
  if [[ ${#only[@]} -gt 0 ]]; then
    for o in "${only[@]}"; do [[ "$o" == "$name" ]] && faults+=("$name"); done
  else
    faults+=("$name")
  fi
done
[[ ${#faults[@]} -gt 0 ]] || { echo "run.sh: no fault selected in $here/faults" >&2; exit 2; }

if [[ -z "$work" ]]; then
  work="$(mktemp -d "${TMPDIR:-/tmp}/ftk-mutation.XXXXXX")"
else
  mkdir -p "$work"
  work="$(cd "$work" && pwd)"
fi
case "$work/" in
  "$repo"/build*/*|"$repo"/out/*|/tmp/*|"${TMPDIR:-/tmp}"/*) ;;
  "$repo"/*) echo "run.sh: --work-dir inside the repository must be under build*/ or out/" >&2
             exit 2 ;;
esac

tree="$work/baseline"     # the tree that is built: unpatched, then each fault in turn
pristine="$work/pristine" # its unpatched source and build, restored before each fault
if [[ $reuse -eq 1 && -d "$tree/build" ]]; then
  if [[ -d "$pristine" ]]; then
    rm -rf "$tree"
    cp -a "$pristine" "$tree"
  fi
  fresh=0
else
  # The source snapshot, taken once so that every fault sees the same tree.
  rm -rf "$tree" "$pristine"
  mkdir -p "$tree/src"
  (cd "$repo" && git ls-files -z -co --exclude-standard |
    while IFS= read -r -d '' f; do [[ -e "$f" || -L "$f" ]] && printf '%s\0' "$f"; done |
    tar --null -T - -cf -) | tar -xf - -C "$tree/src"
  fresh=1
fi

# Check that every patch applies before spending an hour on builds.
for name in "${faults[@]}"; do
  if ! (cd "$tree/src" && patch -p1 --fuzz=0 --dry-run \
      < "$here/faults/$name.patch") > "$work/$name.patch.log" 2>&1; then
    echo "run.sh: FAULT PATCH DOES NOT APPLY: faults/$name.patch" >&2
    cat "$work/$name.patch.log" >&2
    echo "The library changed where the fault is planted: regenerate the patch (see the" \
      "header of run.sh)." >&2
    exit 2
  fi
done

declare -A caught nfail firsts secs buildok
failed_any=0

configure() {  # the unit tests only
  cmake -S "$tree/src" -B "$tree/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DFTK_WARNINGS_AS_ERRORS=ON -DFTK_BUILD_TESTS=ON -DFTK_BUILD_UNIT_TESTS=ON \
    -DFTK_BUILD_APPS=OFF -DFTK_BUILD_BENCHMARKS=OFF -DFTK_BUILD_EXAMPLES=OFF \
    -DFTK_BUILD_FUZZERS=OFF -DFTK_BUILD_PRECOMPILED=OFF -DFTK_BUILD_PACKAGING_TESTS=OFF \
    -DFTK_INSTALL=OFF
}

# The measure-related executables that the tree defines (a file of a unity group has no target
# of its own).
measure_targets() {
  local all t src wanted=(measure_tests core_tests support_test)
  all="$(ninja -C "$tree/build" -t targets all 2>/dev/null | sed 's/:.*//')"
  for src in "$tree"/src/tests/measure/*_test.cpp "$tree"/src/tests/kinematics/*_test.cpp; do
    wanted+=("$(basename "$src" .cpp)")
  done
  for t in "${wanted[@]}"; do
    if grep -qx "$t" <<< "$all"; then echo "$t"; fi
  done
}

build() {  # name
  local targets
  mapfile -t targets < <(measure_targets)
  [[ ${#targets[@]} -gt 0 ]] || { echo "no measure test target found" >> "$work/$1.build.log"; return 1; }
  echo "[$(date +%H:%M:%S)] $1: building ${targets[*]}" >&2
  ninja -C "$tree/build" -j "$jobs" "${targets[@]}" >> "$work/$1.build.log" 2>&1
}

test_tree() {  # name: runs ctest, fills caught/nfail/firsts
  local name="$1" list
  echo "[$(date +%H:%M:%S)] $name: ctest" >&2
  # Tests of executables not built here are *_NOT_BUILT placeholders; `format` needs git.
  (cd "$tree/build" && ctest -j "$jobs" --timeout 900 -E '_NOT_BUILT$|^format$' \
    > "$work/$name.ctest.log" 2>&1) || true
  list="$(sed -n '/The following tests FAILED:/,$p' "$work/$name.ctest.log" |
    sed -n 's/^[[:space:]]*[0-9]\{1,\} - \(.*\) ([A-Za-z ]*)$/\1/p')"
  if ! grep -q 'tests passed' "$work/$name.ctest.log"; then
    list="${list:-ctest did not run (see $name.ctest.log)}"
  fi
  printf '%s\n' "$list" | sed '/^$/d' > "$work/$name.failed"
  if [[ -n "$list" ]]; then
    nfail[$name]=$(grep -c . <<< "$list")
    firsts[$name]="$(head -n 3 <<< "$list" | paste -sd ';' | sed 's/;/; /g')"
    caught[$name]=yes
  fi
}

start_row() {  # name
  buildok[$1]=FAILED
  caught[$1]=no
  nfail[$1]=0
  firsts[$1]=""
  : > "$work/$1.build.log"
}

end_row() {  # name t0
  secs[$1]=$(( $(date +%s) - $2 ))
  echo "[$(date +%H:%M:%S)] $1: build ${buildok[$1]}, ${nfail[$1]} failing, ${secs[$1]} s" >&2
}

# The unpatched tree and its build.
t0=$(date +%s)
start_row baseline
if [[ $fresh -eq 0 ]]; then
  echo "[$(date +%H:%M:%S)] baseline: reusing $tree" >&2
else
  echo "[$(date +%H:%M:%S)] baseline: configure $tree/build" >&2
  configure >> "$work/baseline.build.log" 2>&1 || {
    echo "run.sh: the unpatched tree does not configure:" >&2
    tail -n 30 "$work/baseline.build.log" >&2
    exit 1
  }
fi
if ! build baseline; then
  echo "run.sh: the unpatched tree does not build (see $work/baseline.build.log):" >&2
  tail -n 30 "$work/baseline.build.log" >&2
  exit 1
fi
buildok[baseline]=ok
rm -rf "$pristine"
cp -a "$tree" "$pristine"
names=()
if [[ $baseline -eq 1 ]]; then
  test_tree baseline
  names+=(baseline)
  [[ "${nfail[baseline]}" -eq 0 ]] || failed_any=1
fi
end_row baseline "$t0"

for name in "${faults[@]}"; do
  t0=$(date +%s)
  start_row "$name"
  rm -rf "$tree"
  cp -a "$pristine" "$tree"
  if ! (cd "$tree/src" && patch -p1 --fuzz=0 --no-backup-if-mismatch \
      < "$here/faults/$name.patch") > "$work/$name.patch.log" 2>&1; then
    echo "run.sh: FAULT PATCH DOES NOT APPLY: faults/$name.patch" >&2
    cat "$work/$name.patch.log" >&2
    exit 2
  fi
  if build "$name"; then
    buildok[$name]=ok
    test_tree "$name"
  else
    echo "[$(date +%H:%M:%S)] $name: BUILD FAILED (see $work/$name.build.log)" >&2
    tail -n 20 "$work/$name.build.log" >&2
  fi
  end_row "$name" "$t0"
  names+=("$name")
  if [[ "${caught[$name]}" != yes || "${buildok[$name]}" != ok ]]; then failed_any=1; fi
  if [[ $keep -eq 1 ]]; then
    rm -rf "${work:?}/$name"
    mv "$tree" "$work/$name"
  fi
done
rm -rf "$tree"
cp -a "$pristine" "$tree"

echo
printf '%-22s %-7s %-7s %-7s %-8s %s\n' fault caught build failed seconds "first failing tests"
for name in "${names[@]}"; do
  c="${caught[$name]}"
  [[ "$name" == baseline ]] && c="-"
  printf '%-22s %-7s %-7s %-7s %-8s %s\n' "$name" "$c" "${buildok[$name]}" "${nfail[$name]}" \
    "${secs[$name]}" "${firsts[$name]}"
done
echo
if [[ $failed_any -eq 0 ]]; then
  echo "every fault caught"
  [[ $keep -eq 1 ]] || rm -rf "$work"
else
  [[ $baseline -eq 1 && "${nfail[baseline]:-0}" -ne 0 ]] && echo "THE BASELINE FAILS: fix it first"
  echo "NOT every fault caught; logs in $work"
fi
exit "$failed_any"
