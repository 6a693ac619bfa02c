#!/usr/bin/env bash
# `campelo tune` under Xvfb, driven by --script through the same commands as the keys: orbit,
# move the light, change a parameter, save the style and a screenshot; then `campelo render`
# with the saved style and the printed view flags must reproduce the screenshot.
# Usage: tune_test.sh CAMPELO. Exit 77 (skipped) without xvfb-run.
set -u
campelo=$1
command -v xvfb-run >/dev/null || { echo "xvfb-run not installed"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/script.txt" <<SCRIPT
orbit 30 10
light 150 40
set shading.ambient_brightness 0.5
set lines.width_px 2.0
save $tmp/style.json
screenshot $tmp/shot.png
quit
SCRIPT
xvfb-run -a -s "-screen 0 1280x1024x24" "$campelo" tune --size 160 --script "$tmp/script.txt" >"$tmp/out.txt" 2>"$tmp/err.txt"
rc=$?
passed=0 failed=0
check() { if "${@:2}"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $1"; cat "$tmp/err.txt"; fi; }
check "tune exits 0" test $rc -eq 0
check "screenshot written" test -s "$tmp/shot.png"
check "style saved" grep -q '"ambient_brightness": 0.5' "$tmp/style.json"
flags=$(sed -n 's/^view: campelo render //p' "$tmp/out.txt")
check "view flags printed" test -n "$flags"
# shellcheck disable=SC2086
"$campelo" render $flags --style "$tmp/style.json" -o "$tmp/again.png" >/dev/null
check "the saved style reproduces the screenshot" idiff -fail 0.004 -failpercent 0.5 "$tmp/shot.png" "$tmp/again.png"
# A bad script line fails like a bad flag.
printf 'set shading.ambient 2\n' >"$tmp/bad.txt"
xvfb-run -a "$campelo" tune --size 64 --script "$tmp/bad.txt" >/dev/null 2>"$tmp/bad_err.txt"
check "bad script line exits non-zero" test $? -ne 0
check "bad script line names the key" grep -q "shading.ambient" "$tmp/bad_err.txt"
echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
