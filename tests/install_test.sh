#!/usr/bin/env bash
# `cmake --install` into a fresh prefix, then a project outside the tree finds the package with
# find_package(campelo CONFIG), builds the README's library example against it and runs it, and
# the installed executable renders the default scene.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
for f in bin/campelo include/campelo/campelo.h include/campelo/version.h \
  lib/cmake/campelo/campelo-config.cmake lib/cmake/campelo/campelo-config-version.cmake \
  lib/campelo/campelo_image_io.so lib/campelo/campelo_window.so; do
  [[ -f "$work/prefix/$f" ]] || { echo "FAIL: $f not installed"; exit 1; }
done
# Only the public tier is installed, and it includes nothing that is not installed.
if find "$work/prefix/include/campelo" -mindepth 2 -name '*.h' | grep -q .; then
  echo "FAIL: internal headers installed:"; find "$work/prefix/include/campelo" -mindepth 2; exit 1
fi
if grep -n '#include "' "$work/prefix/include/campelo/"*.h; then
  echo "FAIL: a public header includes an internal one"; exit 1
fi
generator=()
command -v ninja > /dev/null && generator=(-G Ninja)
cmake -S "$source/tests/install_consumer" -B "$work/consumer" "${generator[@]}" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" > "$work/configure.log" ||
  { cat "$work/configure.log"; exit 1; }
cmake --build "$work/consumer" > "$work/build.log" 2>&1 || { tail -40 "$work/build.log"; exit 1; }
"$work/consumer/consumer"
# Images from the installed package: the consumer is told the prefix's module folder (the build
# tree's modules are for the build tree's own binaries only).
"$work/consumer/image_io_consumer" "$work"
# A version the package does not satisfy is refused.
sed 's/find_package(campelo 0.1/find_package(campelo 99.0/' \
  "$source/tests/install_consumer/CMakeLists.txt" > "$work/CMakeLists.txt"
sed -i "s|\${CMAKE_CURRENT_SOURCE_DIR}/../api_example.cpp|$source/tests/api_example.cpp|" \
  "$work/CMakeLists.txt"
if cmake -S "$work" -B "$work/too_new" -DCMAKE_PREFIX_PATH="$work/prefix" > /dev/null 2>&1; then
  echo "FAIL: find_package(campelo 99.0) was satisfied"; exit 1
fi
"$work/prefix/bin/campelo" --version
"$work/prefix/bin/campelo" render --size 96x96 -o "$work/default.png" --quiet
[[ -s "$work/default.png" ]] || { echo "FAIL: the installed campelo wrote no image"; exit 1; }
# The Python module, from the prefix alone (not the build tree).
if [[ -d "$work/prefix/lib/python3/dist-packages/campelo" ]]; then
  (cd "$work" && PYTHONPATH="$work/prefix/lib/python3/dist-packages" /usr/bin/python3 -c \
    "import campelo; p = campelo.render(None, 'paper', width=64, height=64); \
assert p['final'].shape == (64, 64, 3); \
assert campelo.read_image('$work/default.png').shape == (96, 96, 3); \
print('python: campelo', campelo.__version__, campelo.__file__)")
fi
echo "install test: passed"
