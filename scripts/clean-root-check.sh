#!/usr/bin/env bash
# The Quick start on a fresh Debian 12: builds a new Debian 12 root with mmdebstrap (the minbase
# variant: Debian's required packages and apt, nothing else), puts the repository's committed
# state into it (git archive HEAD, as a fresh clone has it), and runs .ci/run there: both Quick start
# lines exactly as the README writes them, as root, with network to the package registry only.
# Prints how long each line took. Needs root and network (deb.debian.org); takes ~25 minutes.
#
#   scripts/clean-root-check.sh [WORK_DIR]     (default /var/tmp/fxr-clean-root; removed first)
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-/var/tmp/fxr-clean-root}
root=$work/root
[ "$(id -u)" -eq 0 ] || { echo "clean-root-check: run as root (chroot, mounts)" >&2; exit 2; }
command -v mmdebstrap >/dev/null || { echo "clean-root-check: mmdebstrap not found: bash scripts/install-deps.sh" >&2; exit 2; }

mounts=()
cleanup() {
    local m
    for ((i = ${#mounts[@]} - 1; i >= 0; --i)); do umount -l "${mounts[i]}" 2>/dev/null || true; done
}
trap cleanup EXIT

rm -rf "$work"
mkdir -p "$work"
echo "== a fresh Debian 12 root in $root"
mmdebstrap --variant=minbase bookworm "$root" http://deb.debian.org/debian >"$work/mmdebstrap.log" 2>&1 ||
    { tail -n 20 "$work/mmdebstrap.log" >&2; echo "clean-root-check: mmdebstrap failed" >&2; exit 1; }
mkdir -p "$root/root/fxr"
git -C "$repo" archive HEAD | tar -x -C "$root/root/fxr"
cp /etc/resolv.conf "$root/etc/resolv.conf"
for m in proc sys dev dev/pts; do
    mount --bind "/$m" "$root/$m"
    mounts+=("$root/$m")
done

echo "== .ci/run in the fresh root (log: $work/ci.log)"
start=$(date +%s)
status=0
chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
    bash -c 'cd /root/fxr && exec bash .ci/run' >"$work/ci.log" 2>&1 || status=$?
end=$(date +%s)
grep -E '^== quick start|Total Test time|tests passed|tests failed' "$work/ci.log" || true
echo "clean root: .ci/run exited $status after $((end - start)) s"
exit "$status"
