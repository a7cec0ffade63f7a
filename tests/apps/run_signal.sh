#!/bin/sh
# Interrupts a tool and checks how it ends (ctest runs it; POSIX sh, kill, sleep):
#   run_signal.sh RC SIGNALS DELAY BOUND WORKDIR OUT PATTERN EXE ARGS...
# starts EXE ARGS in WORKDIR, sends the signals of SIGNALS (comma-separated, e.g. INT or
# INT,TERM) DELAY seconds after the start, one right after another (a run stops within
# milliseconds of the first, so a later second signal would find it gone; two different
# signals, because a second INT sent while the first is still pending merges with it), and
# expects exit code RC within BOUND seconds of the last signal. With RC 5 the CSV file OUT (relative to WORKDIR;
# stdout.txt is the tool's standard output) must hold a header and at least one row, every row
# whole (as many cells as the header, a final newline), and a line of it must match PATTERN
# (an extended regular expression, e.g. the status of the rows so far; - for none); with any
# other RC, OUT must not exist.
set -u
rc_expected=$1 signals=$2 delay=$3 bound=$4 workdir=$5 out=$6 pattern=$7
shift 7
command="$*"
mkdir -p "$workdir" && cd "$workdir" || exit 1
rm -f "$out"
"$@" > stdout.txt 2> stderr.txt &
pid=$!
sleep "$delay"
for s in $(echo "$signals" | tr ',' ' '); do
  kill -s "$s" "$pid" 2> /dev/null
done
# Wait for the end in tenths of a second, up to BOUND seconds.
tenths=0
while kill -0 "$pid" 2> /dev/null && [ "$tenths" -lt $((bound * 10)) ]; do
  sleep 0.1
  tenths=$((tenths + 1))
done
fail() {
  echo "FAIL: $*"
  echo "command: $command (in $workdir), signals $signals after $delay s"
  echo "stderr:"
  cat stderr.txt
  exit 1
}
if kill -0 "$pid" 2> /dev/null; then
  kill -s KILL "$pid"
  wait "$pid"
  fail "still running ${bound} s after SIG$signals"
fi
wait "$pid"
rc=$?
echo "exit code $rc after $tenths tenths of a second"
[ "$rc" = "$rc_expected" ] || fail "exit code $rc, expected $rc_expected"
if [ "$rc_expected" = 5 ]; then
  [ -f "$out" ] || fail "no $out was written"
  [ "$(tail -c 1 "$out" | od -An -c | tr -d ' ')" = '\n' ] || fail "$out does not end a row"
  awk -F, '/^#/ { next } !n { n = NF; next } { ++rows } NF != n { bad = 1 } END { if (!rows || bad) exit 1 }' "$out" ||
    fail "$out is not a header and whole rows:$(cat "$out")"
  [ "$pattern" = - ] || grep -Eq "$pattern" "$out" || fail "no line of $out matches '$pattern':$(cat "$out")"
  cat "$out"
else
  [ ! -e "$out" ] || fail "$out was written"
fi
echo "ok"
