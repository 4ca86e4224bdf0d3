#!/usr/bin/env bash
# Fetches Debian 13 (trixie)'s libgpiod 2.x (libgpiod-dev + libgpiod3) for this machine's
# architecture and unpacks them into a build-only folder, so that the firmware's libgpiod 2.x
# transport (firmware/fxr-panel/gpio_lines_v2.cpp) can be compiled and linked on Debian 12, which ships 1.6.
# Uses a private apt configuration (its own sources list, lists and cache under DEST/apt); the
# system's sources and package state are never touched. Safe to re-run; exits non-zero with a
# message when the download is impossible.
#
#   scripts/fetch-gpiod2.sh [DEST]     (default: build/deps/gpiod2 in the repository)
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
dest=${1:-$repo/build/deps/gpiod2}
root=$dest/root          # the unpacked packages: root/usr/include/gpiod.h, root/usr/lib/<triplet>/
if [[ -f $root/usr/include/gpiod.h && -f $dest/VERSION ]]; then
    echo "libgpiod $(cat "$dest/VERSION") already in $root"
    exit 0
fi

# Trixie's archive keys are in bookworm's debian-archive-keyring since 2023.3+deb12u2; without
# them apt refuses the download (no [trusted=yes] fallback: a tampered package would be linked).
keyring=/usr/share/keyrings/debian-archive-keyring.gpg
apt_dir=$dest/apt
rm -rf "$apt_dir" "$root"
mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$apt_dir/debs" "$root"
echo "deb [signed-by=$keyring] http://deb.debian.org/debian trixie main" >"$apt_dir/sources.list"
apt_opts=(-o "Dir::Etc::SourceList=$apt_dir/sources.list" -o Dir::Etc::SourceParts=/dev/null
          -o "Dir::State::Lists=$apt_dir/lists" -o "Dir::Cache=$apt_dir/cache"
          -o Dir::State::Status=/dev/null -o APT::Architecture="$(dpkg --print-architecture)")

fail() { echo "fetch-gpiod2: $*" >&2; exit 1; }
apt-get "${apt_opts[@]}" -q update >"$apt_dir/update.log" 2>&1 ||
    fail "cannot read the trixie package lists (network?); see $apt_dir/update.log"
(cd "$apt_dir/debs" && apt-get "${apt_opts[@]}" -q download libgpiod-dev libgpiod3) >"$apt_dir/download.log" 2>&1 ||
    fail "cannot download libgpiod-dev and libgpiod3 from trixie; see $apt_dir/download.log"
for deb in "$apt_dir"/debs/*.deb; do dpkg -x "$deb" "$root"; done
[[ -f $root/usr/include/gpiod.h ]] || fail "the packages hold no usr/include/gpiod.h"
dpkg-deb -f "$(ls "$apt_dir"/debs/libgpiod-dev_*.deb)" Version >"$dest/VERSION"
echo "libgpiod $(cat "$dest/VERSION") unpacked into $root"
