#!/usr/bin/env bash
# The integer rule, checked on the real target: fails if fxr_core or the panel drivers (fxr::panel),
# as the suite's Cortex-M0+ build compiled them (tests/cross/cross_build.sh m0plus: an FPU-less CPU,
# the core's three targets), need any soft-float helper, heap function or exception/RTTI runtime, or
# if a bare-metal example was not linked without a C++ runtime.
#
#   check_core_symbols.sh BUILD_DIR          check that build's libraries and examples
#   check_core_symbols.sh --objects FILE...  check given objects/archives only
#
# Only UNDEFINED symbols are inspected: they are what the objects ask the final link to supply.
# Tools can be overridden with NM, AR, CXXFILT. Sourcing this file only defines the functions
# (check_core_symbols_selftest.sh uses that).
set -euo pipefail

NM=${NM:-arm-none-eabi-nm}
AR=${AR:-arm-none-eabi-ar}
CXXFILT=${CXXFILT:-arm-none-eabi-c++filt}

# --- The rules: EREs on raw (mangled) symbol names. -------------------------------------------
# Soft-float: with -mfloat-abi=soft every float/double operation is a call to one of these.
FLOAT_RE='^__aeabi_[fd]'               # RTABI float/double ops, compares and conversions from float:
                                       #   __aeabi_fmul, __aeabi_dadd, __aeabi_fcmplt, __aeabi_f2iz, __aeabi_d2lz, __aeabi_f2d
FLOAT_RE+='|^__aeabi_c[fd]r?cmp'       # flag-setting compares: __aeabi_cfcmpeq, __aeabi_cdrcmple
FLOAT_RE+='|^__aeabi_[a-z]+2[fd]$'     # conversions to float: __aeabi_i2f, __aeabi_ui2d, __aeabi_l2f, __aeabi_ul2d, __aeabi_h2f
FLOAT_RE+='|^__(add|sub|mul|div|neg|cmp|eq|ne|lt|le|gt|ge|unord|extend|trunc|fix|float|powi)[a-z]*[sdtxhb]f'
                                       # libgcc soft-fp (sf=float, df=double, tf/xf=long double, hf/bf=half):
                                       #   __addsf3, __adddf3, __floatsisf, __fixdfsi, __extendsfdf2, __truncdfsf2, __powisf2
                                       #   (integer helpers use si/di modes and never match: __divdi3, __clzsi2)
FLOAT_RE+='|^__(mul|div)[sdtx]c3$'     # complex float multiply/divide: __mulsc3, __divdc3
FLOAT_RE+='|^__gnu_(f2h|h2f|d2h)_'     # GCC half-precision conversions: __gnu_f2h_ieee, __gnu_h2f_ieee
# Heap: the core works in caller-provided storage only.
HEAP_RE='^(malloc|calloc|realloc|reallocarray|free|aligned_alloc|memalign|posix_memalign|valloc|strn?dup)$'
HEAP_RE+='|^_(malloc|calloc|realloc|free|memalign)_r$|^_*sbrk(_r)?$'  # newlib's reentrant allocator, its sbrk
HEAP_RE+='|^_Zn[wa]'                   # every operator new / new[]: _Znwj, _Znam, _ZnwjRKSt9nothrow_t, _ZnajSt11align_val_t
HEAP_RE+='|^_Zd[la]'                   # every operator delete / delete[]: _ZdlPv, _ZdlPvj, _ZdaPvSt11align_val_t
# Exceptions and RTTI: neither the unwinder nor type_info exists on the target.
EH_RE='^__cxa_((allocate|free)_exception|(re)?throw|(begin|end)_catch|end_cleanup|get_exception_ptr)$'
EH_RE+='|^__cxa_(current_exception_type|call_unexpected|call_terminate|init_primary_exception)$'
EH_RE+='|^__cxa_(bad_cast|bad_typeid|throw_bad_array_new_length)$'  # throws from dynamic_cast, typeid, new[]
EH_RE+='|^__gxx_personality_|^__aeabi_unwind_cpp_pr[0-9]$'  # personality routines named by unwind tables
EH_RE+='|^_Unwind_'                    # the unwinder itself: _Unwind_Resume, _Unwind_RaiseException
EH_RE+='|^_ZSt[0-9]+__throw_'          # libstdc++'s throwers, called even from -fno-exceptions code:
                                       #   std::__throw_length_error (_ZSt20__throw_length_errorPKc), __throw_bad_alloc
EH_RE+='|^_ZSt9terminatev$'            # std::terminate, the EH runtime's exit
EH_RE+='|^_ZT[IS]'                     # type_info objects/names defined elsewhere: typeid, catch, _ZTISt9exception
EH_RE+='|^_ZTVN10__cxxabiv1|^__dynamic_cast$'  # vtables of the type_info classes (needed by any type_info
                                       # the objects define themselves), the dynamic_cast runtime

# classify SYMBOL: prints the rule the symbol breaks; nothing if it is allowed.
classify() {
    if [[ $1 =~ $FLOAT_RE ]]; then echo "soft-float helper"
    elif [[ $1 =~ $HEAP_RE ]]; then echo "heap"
    elif [[ $1 =~ $EH_RE ]]; then echo "exceptions/RTTI"
    fi
}

die() { echo "check_core_symbols: FAIL: $*" >&2; exit 1; }

# check_objects FILE...: fails unless every file is a readable object or archive for the target,
# there is at least one object, and no undefined symbol breaks a rule.
check_objects() {
    [ $# -gt 0 ] || die "no object files given"
    local f members objects=0 undefined where sym rule demangled bad=0
    for f in "$@"; do
        [ -f "$f" ] || die "missing: $f"
        case $f in
            *.a) members=$("$AR" t "$f") || die "$AR cannot read $f"
                 objects=$((objects + $(printf '%s' "$members" | grep -c . || true))) ;;
            *)   objects=$((objects + 1)) ;;
        esac
    done
    [ "$objects" -gt 0 ] || die "no object files found in: $*"
    # POSIX format, one line per symbol: "lib.a[obj.o]: name U" or "obj.o: name U".
    undefined=$("$NM" --undefined-only --print-file-name --format=posix "$@") || die "$NM failed on: $*"
    echo "checked $objects object(s), $(printf '%s' "$undefined" | grep -c . || true) undefined symbol(s), in: $*"
    echo "rules: no soft-float helpers (__aeabi_f*/d*, __*sf*/__*df*), no heap (malloc/free, operator new/delete),"
    echo "       no exceptions/RTTI (__cxa_throw, __gxx_personality_v0, _Unwind_*, std::__throw_*, _ZTI*/_ZTS*)"
    while read -r where sym _; do
        rule=$(classify "$sym")
        [ -n "$rule" ] || continue
        demangled=$("$CXXFILT" "$sym" 2>/dev/null || echo "$sym")
        [ "$demangled" = "$sym" ] && demangled="" || demangled=" = $demangled"
        echo "  ${where%:}: $sym$demangled  [$rule]" >&2
        bad=$((bad + 1))
    done <<<"$undefined"
    [ "$bad" -eq 0 ] || die "$bad forbidden symbol(s) above: the core must be integer-only, heap-free and exception-free"
    echo "core symbols OK"
}

main() {
    if [ "${1:-}" = "--objects" ]; then
        shift
        check_objects "$@"
        return
    fi
    [ $# -eq 1 ] || { echo "usage: $0 BUILD_DIR | --objects FILE..." >&2; exit 2; }
    local build=$1 tool setting
    for tool in "$NM" "$AR"; do
        command -v "$tool" >/dev/null ||
            die "$tool not found: as root, bash scripts/install-deps.sh (binutils-arm-none-eabi)"
    done
    # The build the rule is about: the FPU-less CPU's toolchain and every built-in target compiled.
    for setting in 'CMAKE_TOOLCHAIN_FILE:.*arm-none-eabi-cortex-m0plus\.cmake$' 'FXR_TARGET_RGB565:BOOL=ON$' \
                   'FXR_TARGET_GRAY8:BOOL=ON$' 'FXR_TARGET_GRAY4:BOOL=ON$'; do
        grep -Eq "^$setting" "$build/CMakeCache.txt" 2>/dev/null ||
            die "$build is not the Cortex-M0+ build of every target (CMakeCache.txt lacks ${setting%%\$})"
    done
    local elf
    for elf in bare_metal/fxr_bare_metal bare_metal/fxr_bare_metal_qemu bare_metal_panel/fxr_bare_metal_panel; do
        [ -f "$build/examples/$elf.elf" ] || die "no examples/$elf.elf was linked"
    done
    check_objects "$build/src/libfxr.a" "$build/firmware/drivers/panel/libfxr_panel.a"
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then main "$@"; fi
