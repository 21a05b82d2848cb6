#!/usr/bin/env bash
# Installs the built project into a fresh prefix and builds two examples against it with
# find_package(bdpgo), as a user's project would, then runs them.
#   installed_package_test.sh BUILD_DIR SOURCE_DIR [extra cmake arguments for the examples]
set -euo pipefail
BUILD=$(realpath "$1") SOURCE=$(realpath "$2")
shift 2
WORK=$(mktemp -d /tmp/bdpgo_package.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
cmake --install "$BUILD" --prefix "$WORK/prefix" > "$WORK/install.log"
[[ -f $WORK/prefix/lib/cmake/bdpgo/bdpgoConfig.cmake ]] || { echo "no bdpgoConfig.cmake" >&2; exit 1; }
[[ -f $WORK/prefix/include/bdpgo/swarm/agent.hpp ]] || { echo "no headers" >&2; exit 1; }
for example in front_end_agent solve_dgs; do
  cmake -S "$SOURCE/examples/$example" -B "$WORK/$example" -G Ninja \
    -DCMAKE_PREFIX_PATH="$WORK/prefix" "$@" > "$WORK/$example.log" \
    || { cat "$WORK/$example.log" >&2; exit 1; }
  cmake --build "$WORK/$example" >> "$WORK/$example.log" || { cat "$WORK/$example.log" >&2; exit 1; }
done
"$WORK/front_end_agent/example_front_end_agent"
"$WORK/solve_dgs/example_solve_dgs" "$SOURCE/tests/data/small_2d.g2o" 2
echo "installed_package_test: passed"
