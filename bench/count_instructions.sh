#!/usr/bin/env bash
# Instructions per frame on the reference scene (fxr render --preset bench), counted by callgrind:
# a figure that does not depend on the machine's load. For each body, 240x240 and 320x240, wire,
# flat, Gouraud and Phong, it counts the core's render() and (but Phong) the float twin's
# render_float() (clearing the frame not included), then prints
#   1. instructions per frame of both and the ratio core / twin,
#   2. the RAM a frame of the core needs (and the twin's for comparison),
#   3. the cost fit: instructions = a x triangles + b x drawn triangles + c x covered pixels, least
#      squares over every body and size of a renderer and mode, and the per-triangle slope of the
#      three generated spheres, which cover the same pixels.
# Usage: bench/count_instructions.sh [BUILD_DIR] [BODY ...]
#   BUILD_DIR  a build with bench/fxr_count_frames (default build/release; not a sanitizer build)
#   BODY       fer/kocka, real/bunny, ... (under tests/data/models, without .obj) or sphere1k,
#              sphere10k, sphere50k; default the six models of the issue and the three spheres.
# FXR_COUNTS_OUT=FILE also keeps the raw table, a line a case: BODY SIZE MODE RENDERER TRIANGLES
# VERTICES DRAWN COVERED BUFFERS SCRATCH BODY_STORAGE INSTRUCTIONS.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
shift || true
counter="$build/bench/fxr_count_frames"
if [ ! -x "$counter" ]; then
    echo "count_instructions.sh: $counter not found: build the target fxr_count_frames first (it needs valgrind installed when configuring)" >&2
    exit 1
fi
command -v valgrind >/dev/null || { echo "count_instructions.sh: valgrind is not installed" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

if ! valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file="$work/cg" \
    "$counter" "$@" >"$work/cases" 2>"$work/valgrind.log"; then
    grep -v '^==' "$work/valgrind.log" >&2 || true
    echo "count_instructions.sh: fxr_count_frames failed under callgrind (log above)" >&2
    exit 1
fi
# Each dump: "desc: Trigger: Client Request: BODY SIZE MODE RENDERER" and "totals: N".
for dump in "$work"/cg.*; do
    awk '/^desc: Trigger: Client Request: / { sub(/^desc: Trigger: Client Request: /, ""); label = $0 }
         /^totals: / { total = $2 }
         END { if (label != "") print label, total }' "$dump"
done >"$work/counts"

# Joined: BODY SIZE MODE RENDERER TRIANGLES VERTICES DRAWN COVERED BUFFERS SCRATCH BODY_STORAGE INSTRUCTIONS
awk 'NR == FNR { count[$1 " " $2 " " $3 " " $4] = $5; next }
     /^#/ { next }
     { key = $1 " " $2 " " $3 " " $4
       if (!(key in count)) { print "no count for " key > "/dev/stderr"; exit 1 }
       print $0, count[key] }' "$work/counts" "$work/cases" >"$work/joined"
[ -z "${FXR_COUNTS_OUT:-}" ] || cp "$work/joined" "$FXR_COUNTS_OUT"

awk '
function millions(v) { return sprintf("%.2f M", v / 1e6) }
function kib(v) { return sprintf("%.1f", v / 1024) }
{
    body = $1; size = $2; mode = $3; renderer = $4
    if (!(body in seen_body)) { seen_body[body] = 1; bodies[++nb] = body }
    if (!(size in seen_size)) { seen_size[size] = 1; sizes[++ns] = size }
    key = body " " size " " mode " " renderer
    instr[key] = $12; triangles[body] = $5; vertices[body] = $6
    ram[body " " size " " renderer] = $9 + $10 + $11
    buffers[body " " size] = $9; scratch[body " " size] = $10; storage[body] = $11
    n = ++points[mode " " renderer]
    pt[mode " " renderer, n] = $5; pd[mode " " renderer, n] = $7; pp[mode " " renderer, n] = $8; pi[mode " " renderer, n] = $12
}
END {
    split("wire flat gouraud phong", modes, " ")
    print "Instructions per frame (render() only, the frame cleared before), and core / twin"
    print ""
    print "| body (triangles) | size | wire core | wire twin | ratio | flat core | flat twin | ratio | gouraud core | gouraud twin | ratio | phong core |"
    print "|---|---|---|---|---|---|---|---|---|---|---|---|"
    for (b = 1; b <= nb; ++b) for (s = 1; s <= ns; ++s) {
        row = "| " bodies[b] " (" triangles[bodies[b]] ") | " sizes[s]
        for (m = 1; m <= 3; ++m) {
            k = bodies[b] " " sizes[s] " " modes[m]
            row = row " | " millions(instr[k " core"]) " | " millions(instr[k " twin"]) " | " sprintf("%.2f", instr[k " core"] / instr[k " twin"])
        }
        print row " | " millions(instr[bodies[b] " " sizes[s] " phong core"]) " |"
    }
    print ""
    print "RAM per frame of the core, KiB: colour (RGB565) + depth (16 bit), per-vertex scratch"
    print "(ScreenVertex + Q8.8 intensity), the body (Q16.16 positions, Q1.14 normals, triangles); the"
    print "float twin total for comparison"
    print ""
    print "| body (vertices, triangles) | size | colour + depth | scratch | body | core total | twin total |"
    print "|---|---|---|---|---|---|---|"
    for (b = 1; b <= nb; ++b) for (s = 1; s <= ns; ++s) {
        k = bodies[b] " " sizes[s]
        print "| " bodies[b] " (" vertices[bodies[b]] ", " triangles[bodies[b]] ") | " sizes[s] " | " kib(buffers[k]) " | " kib(scratch[k]) " | " kib(storage[bodies[b]]) " | " kib(ram[k " core"]) " | " kib(ram[k " twin"]) " |"
    }
    print ""
    print "Cost fit: instructions = a x triangles + b x drawn triangles + c x covered pixels, least squares"
    print "of the relative residual over every body and size of a renderer and mode (a: transform and"
    print "cull, per face of the body; b: set-up and rows of a face that is drawn; c: per pixel of the"
    print "body in the frame); worst = the largest |residual| / instructions. Sphere slope: (I(sphere50k)"
    print "- I(sphere1k)) / (T(sphere50k) - T(sphere1k)) at " sizes[1] ", the three spheres covering the same pixels."
    print ""
    print "| renderer | mode | per triangle a | per drawn triangle b | per covered pixel c | worst | sphere slope per triangle |"
    print "|---|---|---|---|---|---|---|"
    split("core twin", renderers, " ")
    for (r = 1; r <= 2; ++r) for (m = 1; m <= (renderers[r] == "twin" ? 3 : 4); ++m) {
        g = modes[m] " " renderers[r]; n = points[g]
        for (i = 1; i <= 3; ++i) { rhs[i] = 0; for (j = 1; j <= 3; ++j) A[i, j] = 0 }
        for (k = 1; k <= n; ++k) {
            w = 1 / (pi[g, k] * pi[g, k])  # weight 1/I^2: the relative residual
            x[1] = pt[g, k]; x[2] = pd[g, k]; x[3] = pp[g, k]
            for (i = 1; i <= 3; ++i) { rhs[i] += w * x[i] * pi[g, k]; for (j = 1; j <= 3; ++j) A[i, j] += w * x[i] * x[j] }
        }
        if (!solve3()) { print "| " renderers[r] " | " modes[m] " | - | - | - | - | - |"; continue }
        worst = 0
        for (k = 1; k <= n; ++k) {
            e = pi[g, k] - (c[1] * pt[g, k] + c[2] * pd[g, k] + c[3] * pp[g, k]); if (e < 0) e = -e
            if (e / pi[g, k] > worst) worst = e / pi[g, k]
        }
        lo = "sphere1k " sizes[1] " " modes[m] " " renderers[r]; hi = "sphere50k " sizes[1] " " modes[m] " " renderers[r]
        slope = (lo in instr && hi in instr) ? sprintf("%.0f", (instr[hi] - instr[lo]) / (triangles["sphere50k"] - triangles["sphere1k"])) : "-"
        printf "| %s | %s | %.0f | %.0f | %.1f | %.0f %% | %s |\n", renderers[r], modes[m], c[1], c[2], c[3], 100 * worst, slope
    }
}
# Solves A c = rhs (3 x 3) by Gaussian elimination with partial pivoting; 0 when singular.
function solve3(    i, j, k, p, t, f) {
    for (k = 1; k <= 3; ++k) {
        p = k
        for (i = k + 1; i <= 3; ++i) if ((A[i, k] < 0 ? -A[i, k] : A[i, k]) > (A[p, k] < 0 ? -A[p, k] : A[p, k])) p = i
        if (A[p, k] == 0) return 0
        for (j = 1; j <= 3; ++j) { t = A[k, j]; A[k, j] = A[p, j]; A[p, j] = t }
        t = rhs[k]; rhs[k] = rhs[p]; rhs[p] = t
        for (i = k + 1; i <= 3; ++i) {
            f = A[i, k] / A[k, k]
            for (j = k; j <= 3; ++j) A[i, j] -= f * A[k, j]
            rhs[i] -= f * rhs[k]
        }
    }
    for (i = 3; i >= 1; --i) {
        t = rhs[i]
        for (j = i + 1; j <= 3; ++j) t -= A[i, j] * c[j]
        c[i] = t / A[i, i]
    }
    return 1
}' "$work/joined"
