#!/usr/bin/env bash
# The quick start's second command (and what CI runs): installs what mbm needs, builds it
# with warnings as errors, runs every test (ctest, then the Python module's pytest), then installs mbm to a temporary prefix and builds
# and runs examples/ against the installed package. Tests that need ../shared (the real robots
# and the original's problems) skip with a message when it is absent. Then the sanitizer and
# fuzz stage (scripts/sanitize.sh).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MBM_BUILD_DIR:-$root/build}"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh" -DMBM_WERROR=ON -DMBM_BUILD_TESTS=ON
(cd "$build" && ctest --output-on-failure -j "${MBM_JOBS:-2}" --timeout 900)

# The Python module (app/python) under pytest, with Debian's python3 (numpy, h5py) and the build's
# module and CLI; nothing written into the source tree.
PYTHONPATH="$build/python" MBM_CLI="$build/app/mbm" PYTHONDONTWRITEBYTECODE=1 \
  /usr/bin/python3 -m pytest -q -p no:cacheprovider "$root/tests/python"

# The C++ API: `find_package(mbm)` from an installed prefix, the example built and run on a
# small dataset (the original's box_panda when ../shared is there, else the built-in scene).
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$root/examples" -B "$tmp/build-example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_COMPILE_WARNING_AS_ERROR=ON "${launcher[@]}" >/dev/null
cmake --build "$tmp/build-example"
example="$tmp/build-example/benchmark_dataset"
export MBM_DATA_DIR="$tmp/prefix/share/mbm"  # the installed built-in robots, not the source tree's
shared="${MBM_SHARED:-$root/../shared}"
if [ -d "$shared/problems/box_panda" ]; then
  MBM_PACKAGE_PATH="$shared/packages" "$example" "$shared/packages/motion_bench_maker/configs/robots/panda.yaml" \
    "$shared/problems/box_panda" "$tmp/out" 1 2
else
  mkdir "$tmp/dataset"
  cp "$root/assets/scenes/box.yaml" "$tmp/dataset/scene0001.yaml"
  cp "$root/assets/scenes/box_request.yaml" "$tmp/dataset/request0001.yaml"
  "$example" panda "$tmp/dataset" "$tmp/out" 1 2
fi
test -s "$tmp/out/results.db" && test -s "$tmp/out/summary.csv"
echo "test.sh: tests passed; examples/ built and ran against the installed package"

# The sanitizer and fuzz stage: a clang build under ASan + UBSan with the libFuzzer harnesses,
# the unit tests and the bad-input, fuzz-regression, threaded benchmark and editor window
# tests under it; a clang TSan build and the threaded tests under it; then 30 s per harness
# (MBM_SKIP_SANITIZE=1 skips it on a developer's machine).
if [ "${MBM_SKIP_SANITIZE:-0}" != 1 ]; then
  # (without the installed package's MBM_DATA_DIR of the example above: the tests use the source tree's data)
  env -u MBM_DATA_DIR MBM_SANITIZE_BUILD_DIR="${MBM_SANITIZE_BUILD_DIR:-$build-asan}" \
    MBM_TSAN_BUILD_DIR="${MBM_TSAN_BUILD_DIR:-$build-tsan}" "$root/scripts/sanitize.sh"
fi
