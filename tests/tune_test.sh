#!/usr/bin/env bash
# `campelo tune --script` headless (no display: Qt's offscreen platform, chosen by campelo
# itself) and, when xvfb-run is installed, under Xvfb: orbit, move the light, change
# parameters, save the style and a screenshot; the reproduction command it prints must
# reproduce the screenshot as printed (style file included). Without a display and without
# --script, tune refuses with exit 2.
# Usage: tune_test.sh CAMPELO
set -u
campelo=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passed=0 failed=0
check() { if "${@:2}"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $1"; cat "$tmp/err.txt"; fi; }

cat >"$tmp/script.txt" <<SCRIPT
orbit 30 10
light 150 40
set shading.ambient_brightness 0.5
set lines.width_px 2.0
screenshot $tmp/shot.png
quit
SCRIPT

# Headless: no DISPLAY, no QT_QPA_PLATFORM.
(cd "$tmp" && env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$campelo" tune --size 160 \
  --script "$tmp/script.txt" --save-style "$tmp/style.json" >"$tmp/out.txt" 2>"$tmp/err.txt")
rc=$?
check "headless tune exits 0" test $rc -eq 0
check "screenshot written" test -s "$tmp/shot.png"
check "no Qt warnings on stderr" test ! -s "$tmp/err.txt"
check "the unsaved style is saved for the reproduction" grep -q '"ambient_brightness": 0.5' "$tmp/style.json"
command=$(sed -n 's/^reproduce with: campelo render //p' "$tmp/out.txt")
check "reproduction command names the style" grep -q -- "--style $tmp/style.json" <<<"$command"
# shellcheck disable=SC2086
"$campelo" render ${command/OUT.png/$tmp/again.png} >/dev/null 2>>"$tmp/err.txt"
check "the printed command reproduces the screenshot" idiff -fail 0.004 -failpercent 0.5 "$tmp/shot.png" "$tmp/again.png"

# No display and no script: a clear usage error, not a Qt abort.
env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM "$campelo" tune --size 64 >/dev/null 2>"$tmp/nodisplay.txt"
rc=$?
check "no display without --script exits 2" test $rc -eq 2
check "no display message suggests --script" grep -q -- "--script" "$tmp/nodisplay.txt"

# A bad script line fails like a bad flag, before any window.
printf 'set shading.ambient 2\n' >"$tmp/bad.txt"
env -u DISPLAY "$campelo" tune --size 64 --script "$tmp/bad.txt" >/dev/null 2>"$tmp/bad_err.txt"
check "bad script line exits 2" test $? -eq 2
check "bad script line names the key" grep -q "shading.ambient" "$tmp/bad_err.txt"

# On a real X server (Xvfb), a saved style is the one the reproduction names.
if command -v xvfb-run >/dev/null; then
  sed -i "s|^screenshot|save $tmp/saved.json\nscreenshot|" "$tmp/script.txt"
  xvfb-run -a -s "-screen 0 1280x1024x24" "$campelo" tune --size 160 --script "$tmp/script.txt" \
    >"$tmp/out2.txt" 2>"$tmp/err.txt"
  check "tune under Xvfb exits 0" test $? -eq 0
  check "under Xvfb the saved file is named" grep -q -- "--style $tmp/saved.json" "$tmp/out2.txt"
else
  echo "xvfb-run not installed: the X server run is skipped"
fi
echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
