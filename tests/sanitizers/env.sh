# Sourced by scripts/test.sh and scripts/fuzz.sh: the sanitizer runtime options for the
# sanitizer build (SWIMA_SANITIZE=address,undefined), with this folder's suppressions.
_swima_san_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# abort_on_error: a report kills the test (ctest sees it fail); leaks are reported at exit
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1:suppressions=$_swima_san_dir/ubsan.supp}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$_swima_san_dir/lsan.supp:print_suppressions=0}
unset _swima_san_dir
