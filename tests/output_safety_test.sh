#!/usr/bin/env bash
# What campelo writes never destroys what is there and never calls a failed write a success:
# report folders that are not earlier reports of the same command are refused (exit 2, left as
# they were); devices, FIFOs and links are written through, never replaced; a full disk and a
# lost standard output are failures (exit 1, the reason given); an interrupted command leaves
# no temporary file or folder; a signal its parent ignored stays ignored.
# Usage: output_safety_test.sh CAMPELO SHARED_DIR
set -u
campelo=$(realpath "$1")
shared=$2
tmp=$(mktemp -d)
cleanup() {
  mountpoint -q "$tmp/full" 2>/dev/null && umount "$tmp/full"
  rm -rf "$tmp"
}
trap cleanup EXIT
passed=0
failed=0
check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $name"; fi
}
run() {  # run ARGS... : rc in $rc, stderr in $tmp/err
  timeout 60 "$campelo" "$@" >"$tmp/out" 2>"$tmp/err"
  rc=$?
}
votes=$shared/data/survey/votes.csv
questions=$shared/data/survey/questions.csv

# --report on a folder that is not a campelo report: refused, every file kept.
mkdir -p "$tmp/home/.ssh" "$tmp/home/Documents"
echo key >"$tmp/home/.ssh/id_ed25519"
run survey report "$votes" --questions "$questions" --bootstrap 100 --report "$tmp/home"
check "survey --report HOME: exit 2, got $rc" test $rc -eq 2
check "survey --report HOME: says why" grep -q "not a campelo report" "$tmp/err"
check "survey --report HOME: the folder is kept" test -f "$tmp/home/.ssh/id_ed25519" -a -d "$tmp/home/Documents"
check "survey --report HOME: nothing beside it" test "$(ls -A "$tmp" | grep -c '^\.home')" -eq 0
(cd "$tmp/home" && timeout 60 "$campelo" survey report "$votes" --questions "$questions" --bootstrap 100 --report . >/dev/null 2>"$tmp/err")
rc=$?
check "--report .: exit 2, got $rc" test $rc -eq 2
(cd "$tmp/home/Documents" && timeout 60 "$campelo" survey report "$votes" --questions "$questions" --bootstrap 100 --report .. >/dev/null 2>"$tmp/err")
rc=$?
check "--report ..: exit 2, got $rc" test $rc -eq 2
check "--report . and ..: the folders are kept" test -f "$tmp/home/.ssh/id_ed25519"
# An earlier report of the same command is replaced; one of another command is not.
run survey report "$votes" --questions "$questions" --bootstrap 100 --report "$tmp/rep"
check "survey --report NEW: exit 0, got $rc" test $rc -eq 0
run survey report "$votes" --questions "$questions" --bootstrap 100 --report "$tmp/rep"
check "survey --report EARLIER: replaced, exit 0, got $rc" test $rc -eq 0
check "the report records its kind" grep -q '"report": "survey report"' "$tmp/rep/provenance.json"
printf '{"pairs": []}' >"$tmp/pairs.json"
run evaluate "$tmp/pairs.json" --report "$tmp/rep"
check "evaluate --report SURVEY_REPORT: exit 2, got $rc" test $rc -eq 2
check "evaluate --report SURVEY_REPORT: kept" test -f "$tmp/rep/report.md"

# -o onto things that are not regular files: written through, never replaced.
run style defaults -o /dev/null
check "style defaults -o /dev/null: exit 0, got $rc" test $rc -eq 0
check "/dev/null is still a character device" test -c /dev/null
run survey report "$votes" --questions "$questions" --bootstrap 100 --format json -o /dev/full
check "-o /dev/full: exit 1, got $rc" test $rc -eq 1
check "-o /dev/full: the reason" grep -q "No space left on device" "$tmp/err"
check "/dev/full is still a character device" test -c /dev/full
mkfifo "$tmp/fifo.json"
(timeout 60 cat "$tmp/fifo.json" >"$tmp/fifo_read.json") &
reader=$!
run style defaults -o "$tmp/fifo.json"
wait $reader
check "-o FIFO: exit 0, got $rc" test $rc -eq 0
check "-o FIFO: stays a FIFO" test -p "$tmp/fifo.json"
check "-o FIFO: the reader got the style" grep -q '"ambient_brightness"' "$tmp/fifo_read.json"
echo old >"$tmp/target.png"
ln -s "$tmp/target.png" "$tmp/link.png"
run render --size 64x48 -o "$tmp/link.png"
check "-o LINK: exit 0, got $rc" test $rc -eq 0
check "-o LINK: stays a link" test -L "$tmp/link.png"
check "-o LINK: the target holds the PNG" bash -c "head -c 4 '$tmp/target.png' | grep -q PNG"
run style defaults -o -
check "-o -: standard output" grep -q '"ambient_brightness"' "$tmp/out"

# Standard output that cannot be written is a failure.
for args in "style defaults" "info --json $shared/models/stanford-bunny.obj" "style keys"; do
  timeout 60 "$campelo" $args >/dev/full 2>"$tmp/err"
  rc=$?
  check "$args >/dev/full: exit 1, got $rc" test $rc -eq 1
  check "$args >/dev/full: the reason" grep -q "could not write to standard output" "$tmp/err"
done

# A full disk (a 64 kB tmpfs, as root): exit 1 with the reason, nothing left behind.
mkdir -p "$tmp/full"
if [ "$(id -u)" = 0 ] && mount -t tmpfs -o size=64k campelo-full "$tmp/full" 2>/dev/null; then
  for ext in png jpg tif; do
    run render --size 800x600 -o "$tmp/full/r.$ext"  # every format over 64 kB
    check "render to a full disk (.$ext): exit 1, got $rc" test $rc -eq 1
    check "render to a full disk (.$ext): the reason" grep -q "No space left on device" "$tmp/err"
    check "render to a full disk (.$ext): nothing written" test -z "$(ls -A "$tmp/full")"
  done
  run survey report "$votes" --questions "$questions" --bootstrap 100 --report "$tmp/full/rep"
  check "a report to a full disk: exit 1, got $rc" test $rc -eq 1
  check "a report to a full disk: nothing left" test -z "$(ls -A "$tmp/full")"
  umount "$tmp/full"
else
  echo "skip: the full-disk cases need root and a tmpfs mount"
fi

# Interrupted: a render killed by SIGTERM leaves no temporary file; one whose SIGHUP was
# ignored by its parent (nohup) keeps going and finishes.
mkdir -p "$tmp/sig"
"$campelo" render --size 1600x1200 -o "$tmp/sig/big.png" >/dev/null 2>&1 &
pid=$!
sleep 1.5
kill -TERM $pid 2>/dev/null
wait $pid
check "SIGTERM: no temporary file left" test -z "$(ls -A "$tmp/sig" | grep tmp)"
(
  trap '' HUP
  exec "$campelo" render --size 800x600 -o "$tmp/sig/nohup.png" >/dev/null 2>&1
) &
pid=$!
sleep 0.5
kill -HUP $pid 2>/dev/null
wait $pid
rc=$?
check "nohup: SIGHUP ignored, exit 0, got $rc" test $rc -eq 0
check "nohup: the image is written" test -s "$tmp/sig/nohup.png"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
