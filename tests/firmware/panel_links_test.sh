#!/usr/bin/env bash
# The panel program is built on the platform library, not the host's: no libfxr_host.a in its link,
# no GLM header in its compilation (it once linked fxr_host, and with it the float reference and the
# PNG writer). libpng it needs, through the platform library's texture reader (a textured body on
# the panel reads its PNG textures as fxr render does), and libgpiod.
# Usage: panel_links_test.sh FXR_PANEL BUILD_DIR
set -uo pipefail
panel=$1
build=$2
fail() { echo "FAIL: $*"; exit 1; }
needed=$(readelf -d "$panel" | sed -nE 's/.*\(NEEDED\).*\[(.*)\]/\1/p')
grep -q 'libgpiod' <<<"$needed" || fail "fxr-panel does not need libgpiod: the check reads the wrong file ($needed)"
if [ -f "$build/fxr-panel.link.d" ]; then
    grep -q 'libfxr_host\.a' "$build/fxr-panel.link.d" && fail "fxr-panel's link reads the host library"
    grep -q 'libfxr_platform\.a' "$build/fxr-panel.link.d" || fail "fxr-panel's link does not read libfxr_platform.a"
fi
glm=$(ninja -C "$build" -t deps 2>/dev/null | awk '/^firmware\// { inside = 1; next } /^[^ ]/ { inside = 0 } inside && /glm\//' | head -n 3)
[ -z "$glm" ] || fail "the firmware's objects include GLM: $glm"
echo "fxr-panel: no host library, no GLM"
