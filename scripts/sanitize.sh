#!/usr/bin/env bash
# The sanitizer stage of the tests (scripts/test.sh runs it after the main suite): mbm and its
# tests built with clang under AddressSanitizer + UndefinedBehaviorSanitizer (every report is an
# error), the libFuzzer harnesses with them; then the test suite under those sanitizers; then
# the threaded tests built under ThreadSanitizer; then every fuzz harness for MBM_FUZZ_SECONDS
# (default 30). Usage:
#   scripts/sanitize.sh            # build-asan/ and build-tsan/ beside build/
# Environment: MBM_SANITIZE_BUILD_DIR, MBM_TSAN_BUILD_DIR, MBM_TSAN (0: no TSan stage),
# MBM_FUZZ_SECONDS (0: no fuzzing), MBM_JOBS.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${MBM_SANITIZE_BUILD_DIR:-$root/build-asan}"
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
export CCACHE_BASEDIR="$root"  # cache hits from any clone (the debug info names relative paths)
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DMBM_BUILD_TESTS=ON -DMBM_BUILD_BENCH=OFF -DMBM_SANITIZE=ON -DMBM_FUZZ=ON "${launcher[@]}" >/dev/null
cmake --build "$build"

# Leaks count (LeakSanitizer); the suppressions, all in third-party code, are documented in
# the file. UBSan: a stack trace, and the test fails.
export ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# What runs under the sanitizers. Default (CI): every unit-test program but the fit and
# collision brute-force checks and the per-config generation and solve-rate sweeps (each
# minutes under ASan; they run in the main suite), and the
# integration tests that read bad input (and the bad-input corpus), replay fuzz findings, run
# benchmarks on threads and check that runs do not depend on the thread count. MBM_SANITIZE_TESTS=all runs the whole suite (about an hour here).
heavy='RobotFit\.RealPandaBecomesPrimitives|Spheres\.RandomLinksAreHeld|MeshBvh\.MeshVsMeshEqualsAllTrianglePairs|Spheres\.HoldTheRealUr5Meshes|FreeLink\.MeshVsMeshEqualsBruteForce|PrimitiveFit\.RandomCloudsAreEnclosedExactly|FreeLink\.ConvexVsMeshEqualsBruteForce|Spheres\.ConesAndFlatMeshesAreHeld|RobotFit\.JointHousingBecomesACylinder|MeshBvh\.ClearanceEqualsAllTrianglePairDistances|PrimitiveFit\.SampledCapsuleIsRecovered|BuiltinSpheres\.HoldEveryPointOfEveryLink|Configs/|CommittedDatasets\.|BuiltinRobotTables\.NeverClearAPairInCollision|SolveRate\.|EveryOriginalProblem'
# A test that runs past 300 s gets its stacks printed (scripts/hang_watch.sh), so a hang in
# CI says where it stopped (TSan's slower threads once hung QueryProbe's destructor there: a
# lost wakeup, fixed).
tsan="${MBM_TSAN_BUILD_DIR:-$root/build-tsan}"
"$root/scripts/hang_watch.sh" 300 "$build/" "$tsan/" &
watch=$!
trap 'kill "$watch" 2>/dev/null || true' EXIT
cd "$build"
if [ "${MBM_SANITIZE_TESTS:-ci}" = all ]; then
  ctest --output-on-failure -j "${MBM_JOBS:-2}" --timeout 1800 -E '^EditorWindow\.'
else
  ctest --output-on-failure -j "${MBM_JOBS:-2}" --timeout 1800 -E "$heavy" \
    -L '^test_(core|model|scene|ik|planning|benchmark|generate|report|image|editor|collision)$'
  ctest --output-on-failure -j "${MBM_JOBS:-2}" --timeout 1800 \
    -R '^(CliErrors|InputDefects|FuzzRegressions|CliBenchmark|BadInputCorpus|ReproducibleRuns)\.'
fi
# The editor's real window: GLX unloads Mesa's driver before exit, so its blocks would be
# leaks of an "unknown module"; tests/sanitizer/keep_loaded.cpp keeps it mapped.
LD_PRELOAD="$build/tests/libmbm_keep_loaded.so" ctest --output-on-failure -j "${MBM_JOBS:-2}" --timeout 1800 -R '^EditorWindow\.'

cd "$root"

# ThreadSanitizer: a second clang build (TSan excludes ASan) of mbm and the threaded tests:
# the collision contexts, the benchmark runner, the editor's workers, generation on threads,
# and the CLI runs on worker threads (benchmark, generate, suite, kill and resume, sensing,
# the editor's window). Every report ends the test (halt_on_error); the suppressions, all in
# third-party code built without TSan (OMPL, Mesa's llvmpipe, LLVM), are documented in
# scripts/tsan.supp. MBM_TSAN=0 skips it.
if [ "${MBM_TSAN:-1}" != 0 ]; then
  CC=clang CXX=clang++ cmake -S "$root" -B "$tsan" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DMBM_BUILD_TESTS=ON -DMBM_BUILD_BENCH=OFF -DMBM_SANITIZE_THREAD=ON "${launcher[@]}" >/dev/null
  cmake --build "$tsan" --target mbm test_collision test_benchmark test_editor test_generate test_integration
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/scripts/tsan.supp"
  cd "$tsan"
  ctest --output-on-failure -j "${MBM_JOBS:-2}" --timeout 1800 -E "$heavy" \
    -L '^test_(collision|benchmark|editor)$'
  ctest --output-on-failure -j "${MBM_JOBS:-2}" --timeout 1800 \
    -R '^(Generator\.DatasetIsTheSameWhateverTheThreadsAndResumes|CompatOriginal\.SameBytesWhateverTheThreads|(CliBenchmark|ReproducibleRuns|CliGenerate|CliSuite|KillResume|CliSense|EditorWindow)\..*)$'
  cd "$root"
fi

seconds="${MBM_FUZZ_SECONDS:-30}"
if [ "$seconds" != 0 ]; then
  "$root/scripts/fuzz.sh" "$seconds" "$build"
fi
echo "sanitize.sh: the suite passed under ASan + UBSan and its threaded tests under TSan; fuzz harnesses ran ${seconds} s each"
