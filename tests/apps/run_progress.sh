#!/bin/sh
# Checks that a long run shows it is alive on a stderr that is not a terminal (ctest runs it;
# POSIX sh plus GNU date's %N):
#   run_progress.sh WITHIN RC BOUND WORKDIR PATTERN EXE ARGS...
# starts EXE ARGS in WORKDIR with stderr into a file and expects a line matching PATTERN (an
# extended regular expression) there within WITHIN seconds of the start. With RC 5 the run is
# then interrupted (SIGINT), for work that would go on for minutes; either way it must end with
# exit code RC within BOUND seconds of the start.
set -u
within=$1 rc_expected=$2 bound=$3 workdir=$4 pattern=$5
shift 5
command="$*"
mkdir -p "$workdir" && cd "$workdir" || exit 1
now() { date +%s%N; }
start=$(now)
"$@" > stdout.txt 2> stderr.txt &
pid=$!
fail() {
  echo "FAIL: $*"
  echo "command: $command (in $workdir)"
  echo "stderr:"
  cat stderr.txt
  kill -s KILL "$pid" 2> /dev/null
  exit 1
}
seen=
while [ -z "$seen" ]; do
  elapsed=$((($(now) - start) / 1000000))
  if grep -Eq "$pattern" stderr.txt; then
    seen=$elapsed
  elif ! kill -0 "$pid" 2> /dev/null; then
    fail "the run ended after $elapsed ms without a line matching '$pattern'"
  elif [ "$elapsed" -gt $((within * 1000)) ]; then
    fail "no line matching '$pattern' within $within s"
  else
    sleep 0.05
  fi
done
echo "a progress line after $seen ms"
[ "$rc_expected" = 5 ] && kill -s INT "$pid"
while kill -0 "$pid" 2> /dev/null; do
  [ $((($(now) - start) / 1000000000)) -lt "$bound" ] || fail "still running after $bound s"
  sleep 0.1
done
wait "$pid"
rc=$?
[ "$rc" = "$rc_expected" ] || fail "exit code $rc, expected $rc_expected"
echo "exit code $rc; stderr:"
cat stderr.txt
echo "ok"
