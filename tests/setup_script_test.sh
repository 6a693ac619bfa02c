#!/usr/bin/env bash
# scripts/setup.sh keeps the generator of a build folder configured before (a Makefiles build/
# must not meet `-G Ninja`), picks Ninja for a new one, and builds in CAMPELO_BUILD_DIR. cmake is
# replaced by a stub that records its arguments, so nothing is configured or built here.
# Usage: setup_script_test.sh SOURCE_DIR
set -u
source_dir=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/bin" "$tmp/repo/scripts"
cp "$source_dir/scripts/setup.sh" "$tmp/repo/scripts/"
cat >"$tmp/bin/cmake" <<'STUB'
#!/usr/bin/env bash
echo "$*" >>"$CMAKE_LOG"
STUB
chmod +x "$tmp/bin/cmake"
passed=0 failed=0
check() { if "${@:2}"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAIL: $1"; cat "$tmp/log" 2>/dev/null; fi; }
run() { (cd "$tmp/repo" && PATH="$tmp/bin:$PATH" CMAKE_LOG="$tmp/log" CAMPELO_SKIP_APT=1 "$@" scripts/setup.sh >/dev/null); }

# A new folder: Ninja.
rm -f "$tmp/log"; run env
check "a new build folder is configured with Ninja" grep -q -- "-B build -G Ninja" "$tmp/log"
# A folder configured before (with Makefiles): no generator flag, so CMake keeps its own.
mkdir -p "$tmp/repo/build" && echo "CMAKE_GENERATOR:INTERNAL=Unix Makefiles" >"$tmp/repo/build/CMakeCache.txt"
rm -f "$tmp/log"; run env
check "an existing build folder keeps its generator" test -z "$(grep -- '-G' "$tmp/log")"
check "and is still built" grep -q -- "--build build" "$tmp/log"
# Another folder by name.
rm -f "$tmp/log"; run env CAMPELO_BUILD_DIR=mybuild
check "CAMPELO_BUILD_DIR names the folder" grep -q -- "-B mybuild -G Ninja" "$tmp/log"
echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
