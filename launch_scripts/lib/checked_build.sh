# The checked build (source it): clang with AddressSanitizer, UndefinedBehaviorSanitizer and
# libFuzzer's coverage instrumentation (LEANGUARD_FUZZ, cmake/LeanGuardSanitizers.cmake) in a
# build folder of its own, $LEANGUARD_SANITIZE_BUILD_DIR (default build-sanitize/ at the top of
# the repo). launch_scripts/sanitize.sh builds the unit tests in it, launch_scripts/fuzz.sh the
# fuzz targets; one configuration serves both, so each library is compiled once. Warnings are
# errors in build/ (gcc, test.sh); clang's own extra ones are shown here, not fatal, so that a
# warning only clang gives never stops the checks.
#   lg_checked_build TARGET...   install the dependencies, configure, build the targets
# $LEANGUARD_BUILD_JOBS (default: every core) bounds the build's parallelism.

lg_checked_repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
LG_CHECKED_BUILD_DIR="${LEANGUARD_SANITIZE_BUILD_DIR:-$lg_checked_repo/build-sanitize}"

# Sanitizer reports go to stderr with symbolized stacks; any report fails the program. One
# check is off: Debian's Fast DDS 2.9.1 deletes each DataWriter's statistics part through a
# pointer to a smaller type (RTPSWriter::~RTPSWriter, StatisticsWriterImpl), a mismatch inside
# the library that every deleted writer would report.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:new_delete_type_mismatch=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
if [ -z "${ASAN_SYMBOLIZER_PATH:-}" ] && command -v llvm-symbolizer > /dev/null; then
  export ASAN_SYMBOLIZER_PATH="$(command -v llvm-symbolizer)"
fi

lg_checked_build() {
  "$lg_checked_repo/launch_scripts/install_deps.sh"
  mkdir -p "$LG_CHECKED_BUILD_DIR"
  cmake -S "$lg_checked_repo" -B "$LG_CHECKED_BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DLEANGUARD_FUZZ=ON \
    -DLEANGUARD_WERROR=OFF > "$LG_CHECKED_BUILD_DIR/configure.log" 2>&1 ||
    { cat "$LG_CHECKED_BUILD_DIR/configure.log"; return 1; }
  cmake --build "$LG_CHECKED_BUILD_DIR" -j"${LEANGUARD_BUILD_JOBS:-$(nproc)}" --target "$@"
}
