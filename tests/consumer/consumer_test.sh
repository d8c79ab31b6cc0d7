#!/usr/bin/env bash
# The installed CMake package as another project uses it (cmake/CapsphInstall.cmake):
#   consumer_test.sh BUILD_DIR WORK_DIR SCENE [key=value ...]
# installs BUILD_DIR into WORK_DIR/prefix, checks the installed layout (capsphConfig.cmake, the
# program, the headers, share/capsph), configures and builds tests/consumer against that prefix
# alone (find_package(capsph)), runs SCENE through the library, and checks that the run equals
# the installed `capsph run` of the same scene bit for bit (snapshots, series, checkpoint).
set -euo pipefail
build=$1 work=$2 scene=$3
shift 3
here=$(cd "$(dirname "$0")" && pwd)
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix

cmake --install "$build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }
for f in lib/cmake/capsph/capsphConfig.cmake lib/cmake/capsph/capsphTargets.cmake bin/capsph \
         include/capsph/solver/run_driver.hpp include/capsph/forces/momentum_pairs.hpp \
         share/capsph/scripts/figures_study.py share/capsph/cases/dam_break.toml \
         share/capsph/data/tradeoff_table.toml; do
  [ -e "$prefix/$f" ] || fail "the install has no $f"
done

# CMAKE_PREFIX_PATH is the install only: every other dependency is found the way a consumer's
# build finds it (capsphConfig.cmake's find_dependency).
cmake -S "$here" -B "$work/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
      >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "configure against the install"; }
cmake --build "$work/build" -j "${CAPSPH_JOBS:-2}" >"$work/build.log" 2>&1 ||
  { tail -30 "$work/build.log"; fail "build of the consumer"; }

sets=()
for o in "$@"; do sets+=(--set "$o"); done
"$work/build/run_scene_with_capsph" "$scene" "$work/library_run" "$@" >"$work/library.log" 2>&1 ||
  { cat "$work/library.log"; fail "the consumer's run"; }
"$prefix/bin/capsph" run "$scene" --out "$work/program_run" --quiet --threads 1 "${sets[@]}" \
  >"$work/program.log" 2>&1 || { cat "$work/program.log"; fail "the installed program's run"; }
/usr/bin/python3 "$here/../cli/check_restart.py" compare "$work/program_run" "$work/library_run"
echo "ok: consumer built against $prefix and ran $(basename "$scene") through capsph::core"
