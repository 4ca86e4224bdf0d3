#!/usr/bin/env bash
# Tests check_core_symbols.sh itself: compiles small Cortex-M0+ objects that break (and keep) the
# integer rule and checks that the checker flags exactly the bad ones.
#
#   check_core_symbols_selftest.sh WORK_DIR
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=tests/check_core_symbols.sh
. "$here/check_core_symbols.sh"   # defines classify and check_objects; the rules live only there

[ $# -eq 1 ] || { echo "usage: $0 WORK_DIR" >&2; exit 2; }
work=$1
mkdir -p "$work"
CXX=${CXX_M0:-arm-none-eabi-g++}
command -v "$CXX" >/dev/null ||
    die "$CXX not found: apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-dev"
flags=(-std=c++20 -O2 -mcpu=cortex-m0plus -mthumb -mfloat-abi=soft -fno-exceptions -fno-rtti)
failures=0
fail() { echo "selftest: FAIL: $*" >&2; failures=$((failures + 1)); }

# Integer-only code that needs the allowed libgcc/libc helpers: it must pass.
cat >"$work/good.cpp" <<'EOF'
#include <cstdint>
#include <cstring>
std::int64_t div64(std::int64_t a, std::int64_t b) { return a / b; }       // __aeabi_ldivmod
std::uint64_t mul64(std::uint64_t a, std::uint64_t b) { return a * b; }    // __aeabi_lmul
unsigned udiv(unsigned a, unsigned b) { return a % b; }                    // __aeabi_uidivmod
int clz(std::uint64_t v) { return __builtin_clzll(v); }                    // __clzdi2
void copy(char* d, const char* s, unsigned n) { std::memcpy(d, s, n); }    // memcpy
EOF
# Float and heap use, the way a slip into the core would look.
cat >"$work/float_heap.cpp" <<'EOF'
float scale(float a, float b) { return a * b; }        // __aeabi_fmul
double widen(int i) { return i; }                      // __aeabi_i2d
int to_int(double d) { return static_cast<int>(d); }   // __aeabi_d2iz
float power(float x, int n) { return __builtin_powif(x, n); }  // __powisf2
int* make() { return new int(1); }                     // _Znwj
int* make_n(unsigned n) { return new int[n]; }         // _Znaj
void drop(int* p) { delete p; }                        // _ZdlPvj
EOF
# Exceptions and RTTI (compiled with them switched on).
cat >"$work/eh_rtti.cpp" <<'EOF'
#include <typeinfo>
struct Base { virtual ~Base(); };
int checked(int x) { if (x < 0) throw x; return x; }          // __cxa_allocate_exception, __cxa_throw
const std::type_info& base_type() { return typeid(Base); }    // _ZTI4Base
struct Local {};
const std::type_info& local_type() { return typeid(Local); }  // _ZTVN10__cxxabiv117__class_type_infoE
EOF
"$CXX" "${flags[@]}" -c "$work/good.cpp" -o "$work/good.o"
"$CXX" "${flags[@]}" -c "$work/float_heap.cpp" -o "$work/float_heap.o"
"$CXX" "${flags[@]}" -fexceptions -frtti -c "$work/eh_rtti.cpp" -o "$work/eh_rtti.o"
rm -f "$work/bad.a" "$work/empty.a"
"$AR" qc "$work/bad.a" "$work/float_heap.o" "$work/eh_rtti.o"
"$AR" qc "$work/empty.a"
echo "not an object" >"$work/junk.o"

# run_checker NAME EXPECTED_RC FILE...: runs the checker on FILEs, keeps its output in NAME.log.
run_checker() {
    local name=$1 expected=$2 rc=0
    shift 2
    "$here/check_core_symbols.sh" --objects "$@" >"$work/$name.log" 2>&1 || rc=$?
    if [ "$rc" -eq "$expected" ]; then echo "ok: $name (exit $rc)"; else fail "$name: exit $rc, expected $expected"; cat "$work/$name.log" >&2; fi
}
run_checker good 0 "$work/good.o"
grep -q "core symbols OK" "$work/good.log" || fail "good: no 'core symbols OK'"
run_checker bad 1 "$work/bad.a"
for sym in __aeabi_fmul __aeabi_i2d __aeabi_d2iz __powisf2 _Znwj _Znaj _ZdlPvj \
           __cxa_allocate_exception __cxa_throw __aeabi_unwind_cpp_pr0 _ZTIi _ZTI4Base \
           _ZTVN10__cxxabiv117__class_type_infoE; do
    grep -q "float_heap.o\]: $sym\b\|eh_rtti.o\]: $sym\b" "$work/bad.log" || fail "bad: $sym not reported with its object"
done
run_checker missing 1 "$work/does-not-exist.a"
run_checker empty_archive 1 "$work/empty.a"
run_checker not_an_object 1 "$work/junk.o"
run_checker no_files 1

# The rules on names that are hard to produce from a small source file.
for sym in __addsf3 __adddf3 __mulsf3 __floatsisf __floatundidf __fixdfsi __fixunssfdi __extendsfdf2 \
           __truncdfsf2 __aeabi_fadd __aeabi_dcmplt __aeabi_fcmpun __aeabi_cfcmple __aeabi_cdrcmple \
           __aeabi_l2f __aeabi_ul2d __aeabi_f2lz __aeabi_d2ulz __aeabi_f2d __aeabi_d2f __aeabi_h2f __mulsc3 \
           __gnu_h2f_ieee malloc calloc realloc free _malloc_r _free_r _sbrk _Znwm _Znam _ZnwjRKSt9nothrow_t \
           _ZnajSt11align_val_t _ZdlPv _ZdaPv _ZdlPvm _ZdlPvSt11align_val_t __cxa_begin_catch __cxa_end_catch \
           __cxa_rethrow __cxa_end_cleanup __gxx_personality_v0 __aeabi_unwind_cpp_pr0 _Unwind_Resume \
           _ZSt20__throw_length_errorPKc _ZSt17__throw_bad_allocv _ZTISt9exception _ZTSSt9exception \
           _ZTVN10__cxxabiv120__si_class_type_infoE __dynamic_cast; do
    [ -n "$(classify "$sym")" ] || fail "rule misses $sym"
done
for sym in __aeabi_idiv __aeabi_uidivmod __aeabi_ldivmod __aeabi_uldivmod __aeabi_lmul __aeabi_llsl \
           __aeabi_lasr __aeabi_lcmp __aeabi_memcpy __aeabi_memclr4 __divdi3 __udivmoddi4 __clzsi2 __ffsdi2 \
           __popcountsi2 __cxa_pure_virtual __cxa_guard_acquire memcpy memset strlen \
           _ZN3fxr17parse_decimal_q32ESt17basic_string_viewIcSt11char_traitsIcEE _ZN3fxr4freeEv; do
    [ -z "$(classify "$sym")" ] || fail "rule wrongly flags $sym as $(classify "$sym")"
done

[ "$failures" -eq 0 ] || { echo "check_core_symbols selftest: $failures failure(s)" >&2; exit 1; }
echo "check_core_symbols selftest OK: flags soft-float, heap and exception/RTTI symbols, passes integer code"
