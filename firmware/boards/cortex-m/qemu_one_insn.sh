# Sourced by the instruction counters (bench/arm_counts.sh, firmware/fxr-oled/count_oled.sh): sets
# one_insn to the qemu-system-arm options that make each translation block one guest instruction,
# so that `-d exec,nochain` logs one line per instruction executed (-singlestep before qemu 8.1).
version=$(qemu-system-arm --version | sed -nE '1s/.*version ([0-9]+)\.([0-9]+).*/\1 \2/p')
read -r major minor <<<"$version"
if [ "$major" -gt 8 ] || { [ "$major" -eq 8 ] && [ "$minor" -ge 1 ]; }; then
    # shellcheck disable=SC2054 # the commas are qemu's
    one_insn=(-accel tcg,one-insn-per-tb=on)
else
    one_insn=(-singlestep)
fi
