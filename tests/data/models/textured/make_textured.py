#!/usr/bin/env python3
"""Writes fxr's textured test data (tests/data/models/textured/README.md says what each file is).

Run it from anywhere: every file is written next to this script. The output is deterministic:
re-running it gives byte-identical files (fixed number formatting, PNGs written by Pillow with no
timestamps and optimize=False). Needs Python 3 and Pillow (Debian: python3-pil) only.

All files written here are CC0-1.0.
"""

import math
import os

from PIL import Image

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = "# source: written by make_textured.py for fxr's tests (tests/data/models/textured/README.md), license: CC0-1.0"


# ---------------------------------------------------------------------------------------------
# helpers

def num(x):
    """A short decimal: at most 6 decimals, no exponent, no trailing zeros, no '-0'."""
    s = "%.6f" % x
    s = s.rstrip("0").rstrip(".")
    if s in ("-0", ""):
        s = "0"
    return s


def vec(*xs):
    return " ".join(num(x) for x in xs)


def write_text(name, lines):
    with open(os.path.join(HERE, name), "w", newline="\n", encoding="ascii") as f:
        f.write("\n".join(lines) + "\n")


def write_bytes(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def save_png(image, name):
    image.save(os.path.join(HERE, name), format="PNG", optimize=False)


def image_from_function(width, height, colour_at):
    """An RGB image whose pixel (x, y) (y = 0 the top row) is colour_at(x, y)."""
    data = bytearray()
    for y in range(height):
        for x in range(width):
            data.extend(colour_at(x, y))
    return Image.frombytes("RGB", (width, height), bytes(data))


def textured_material(name, texture, comment=None):
    lines = [SOURCE]
    if comment:
        lines.append("# " + comment)
    lines += [
        "newmtl " + name,
        "Ka 1 1 1",
        "Kd 1 1 1",
        "Ks 0 0 0",
        "map_Kd " + texture,
    ]
    return lines


# ---------------------------------------------------------------------------------------------
# 1. numbered_cube: a die-numbered cube on a 3x2 atlas (192x128, not a power of two)

CELL = 64
ATLAS_COLS, ATLAS_ROWS = 3, 2
CELL_COLOURS = {
    1: (235, 60, 60),    # red
    2: (60, 200, 80),    # green
    3: (70, 120, 240),   # blue
    4: (240, 210, 40),   # yellow
    5: (220, 70, 200),   # magenta
    6: (50, 210, 220),   # cyan
}
DIGIT_COLOUR = (20, 20, 20)
BORDER_COLOUR = (0, 0, 0)
BORDER = 2

# Seven-segment digits: segments a (top), b (top right), c (bottom right), d (bottom),
# e (bottom left), f (top left), g (middle); plus a decimal point "p" at the bottom right
# that makes a rotated or mirrored digit obvious.
SEGMENTS = {
    1: "bcp",
    2: "abgedp",
    3: "abgcdp",
    4: "fgbcp",
    5: "afgcdp",
    6: "afgecdp",
}


def segment_boxes():
    """Boxes (x0, y0, x1, y1), right/bottom exclusive, in a cell's own pixel coordinates."""
    t = 7                   # stroke thickness
    x0, x1 = 15, 41         # digit box: 26 wide
    y0, y1 = 10, 54         # 44 high
    ym = 32                 # middle
    h = t // 2
    return {
        "a": (x0, y0, x1, y0 + t),
        "d": (x0, y1 - t, x1, y1),
        "g": (x0, ym - h, x1, ym - h + t),
        "f": (x0, y0, x0 + t, ym + h + 1),
        "b": (x1 - t, y0, x1, ym + h + 1),
        "e": (x0, ym - h, x0 + t, y1),
        "c": (x1 - t, ym - h, x1, y1),
        "p": (x1 + 3, y1 - t, x1 + 3 + t, y1),
    }


def cell_origin(k):
    """Top-left pixel of cell k (1..6): cells 1-3 in the top row, 4-6 in the bottom row."""
    col = (k - 1) % ATLAS_COLS
    row = (k - 1) // ATLAS_COLS
    return col * CELL, row * CELL


def make_numbered_atlas():
    image = Image.new("RGB", (ATLAS_COLS * CELL, ATLAS_ROWS * CELL), BORDER_COLOUR)
    boxes = segment_boxes()
    for k in range(1, 7):
        ox, oy = cell_origin(k)
        image.paste(CELL_COLOURS[k], (ox + BORDER, oy + BORDER, ox + CELL - BORDER, oy + CELL - BORDER))
        for s in SEGMENTS[k]:
            bx0, by0, bx1, by1 = boxes[s]
            image.paste(DIGIT_COLOUR, (ox + bx0, oy + by0, ox + bx1, oy + by1))
    save_png(image, "numbered_cube.png")


def cell_uv(k):
    """(u0, v0, u1, v1) of cell k, with v = 0 at the image's bottom row (OBJ convention)."""
    ox, oy = cell_origin(k)
    w, h = ATLAS_COLS * CELL, ATLAS_ROWS * CELL
    u0, u1 = ox / w, (ox + CELL) / w
    v1 = 1 - oy / h             # the cell's top row
    v0 = 1 - (oy + CELL) / h    # the cell's bottom row
    return u0, v0, u1, v1


CUBE_POSITIONS = [
    (-1, -1, -1), (1, -1, -1), (1, 1, -1), (-1, 1, -1),
    (-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1),
]

# Face k: (label, corners bottom-left, bottom-right, top-right, top-left as seen from outside,
# counter-clockwise; 1-based position indices). Opposite faces add up to 7, like a die.
CUBE_FACES = [
    (1, "+z (front), +x to the right", (5, 6, 7, 8)),
    (2, "+x (right), -z to the right", (6, 2, 3, 7)),
    (3, "+y (top), digit's top toward -z, +x to the right", (8, 7, 3, 4)),
    (4, "-y (bottom), digit's top toward +z, +x to the right", (1, 2, 6, 5)),
    (5, "-x (left), +z to the right", (1, 5, 8, 4)),
    (6, "-z (back), -x to the right", (2, 1, 4, 3)),
]


def make_numbered_cube():
    make_numbered_atlas()
    write_text("numbered_cube.mtl", textured_material("numbers", "numbered_cube.png"))
    lines = [
        SOURCE,
        "# A cube from -1 to 1: 8 shared positions, 24 texture coordinates (one per face corner), six quads",
        "# counter-clockwise from outside. Face k shows cell k of numbered_cube.png (3x2 cells of 64x64).",
        "mtllib numbered_cube.mtl",
    ]
    for p in CUBE_POSITIONS:
        lines.append("v " + vec(*p))
    for k, _, _ in CUBE_FACES:
        u0, v0, u1, v1 = cell_uv(k)
        lines.append("# cell %d" % k)
        for uv in ((u0, v0), (u1, v0), (u1, v1), (u0, v1)):
            lines.append("vt " + vec(*uv))
    lines.append("usemtl numbers")
    for i, (k, label, corners) in enumerate(CUBE_FACES):
        lines.append("# face %d: %s" % (k, label))
        lines.append("f " + " ".join("%d/%d" % (c, 4 * i + j + 1) for j, c in enumerate(corners)))
    write_text("numbered_cube.obj", lines)


# ---------------------------------------------------------------------------------------------
# 2. checker_plane: a quad in y = 0 with uv 0..4 (texture repeats 4x4 times)

CHECKER_WHITE = (255, 255, 255)
CHECKER_BLUE = (30, 40, 120)


def make_checker_png():
    def colour(x, y):
        return CHECKER_WHITE if (x // 8 + y // 8) % 2 == 0 else CHECKER_BLUE
    save_png(image_from_function(64, 64, colour), "checker.png")


def make_checker_plane():
    make_checker_png()
    write_text("checker_plane.mtl", [
        SOURCE, "newmtl checker", "Ka 1 1 1", "Kd 1 1 1", "Ks 0 0 0", "map_Kd checker.png"])
    write_text("checker_plane.obj", [
        SOURCE,
        "# A square in the y = 0 plane, facing +y, two triangles; uv runs 0..4 so checker.png repeats 4x4 times.",
        "mtllib checker_plane.mtl",
        "v -1 0 1",
        "v 1 0 1",
        "v 1 0 -1",
        "v -1 0 -1",
        "vt 0 0",
        "vt 4 0",
        "vt 4 4",
        "vt 0 4",
        "usemtl checker",
        "f 1/1 2/2 3/3",
        "f 1/1 3/3 4/4",
    ])


# ---------------------------------------------------------------------------------------------
# 3. uv_sphere: 24 segments x 12 rings, latlong.png (360x180)

SEGS, RINGS = 24, 12


def make_latlong_png():
    tints = {
        (True, True): (250, 226, 226),    # north, longitude 0..180: pink
        (True, False): (250, 245, 212),   # north, longitude 180..360: yellow
        (False, True): (220, 234, 252),   # south, longitude 0..180: blue
        (False, False): (222, 247, 222),  # south, longitude 180..360: green
    }
    line = (60, 60, 70)
    red = (220, 30, 30)
    green = (20, 160, 40)

    def on_line(p, period):
        # 2-pixel lines straddling each multiple of the period: pixels period*k - 1 and period*k
        return p % period in (0, period - 1)

    def colour(x, y):
        # pixel x covers longitude x..x+1 degrees (u = longitude / 360), row y covers latitude
        # 90-y..89-y degrees (row 0 at the north pole, the top of the image = v 1)
        if x in (359, 0):
            return green                  # prime meridian, split over the seam u = 0 = 1
        if y in (89, 90):
            return red                    # equator
        if on_line(x, 30) or (on_line(y, 30) and 0 < y < 179):
            return line
        return tints[(y < 90, x < 180)]

    save_png(image_from_function(360, 180, colour), "latlong.png")


def make_uv_sphere():
    make_latlong_png()
    write_text("uv_sphere.mtl", [
        SOURCE, "newmtl grid", "Ka 1 1 1", "Kd 1 1 1", "Ks 0 0 0", "map_Kd latlong.png"])

    # positions: north pole, rings 1..RINGS-1 (SEGS each, longitude j * 360/SEGS), south pole.
    # Longitude 0 points to +z, longitude 90 to +x (east is to the right seen from outside).
    positions = [(0.0, 1.0, 0.0)]
    for i in range(1, RINGS):
        theta = math.pi * i / RINGS
        for j in range(SEGS):
            phi = 2 * math.pi * j / SEGS
            positions.append((math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi)))
    positions.append((0.0, -1.0, 0.0))

    def pos_index(i, j):  # ring i in 1..RINGS-1, segment j in 0..SEGS (SEGS wraps to 0)
        return 2 + (i - 1) * SEGS + (j % SEGS)

    north, south = 1, len(positions)

    # texture coordinates: north pole corners (one per segment), ring columns 0..SEGS
    # (column SEGS repeats column 0 with u = 1: the seam), south pole corners.
    uvs = []
    for j in range(SEGS):
        uvs.append(((j + 0.5) / SEGS, 1.0))
    for i in range(1, RINGS):
        for j in range(SEGS + 1):
            uvs.append((j / SEGS, 1 - i / RINGS))
    for j in range(SEGS):
        uvs.append(((j + 0.5) / SEGS, 0.0))

    def north_uv(j):
        return 1 + j

    def ring_uv(i, j):
        return 1 + SEGS + (i - 1) * (SEGS + 1) + j

    def south_uv(j):
        return 1 + SEGS + (RINGS - 1) * (SEGS + 1) + j

    lines = [
        SOURCE,
        "# A UV sphere of radius 1: %d segments x %d rings, poles as single vertices, counter-clockwise" % (SEGS, RINGS),
        "# from outside. Seam at longitude 0 (+z): positions shared, vt column repeated with u = 0 and u = 1.",
        "mtllib uv_sphere.mtl",
    ]
    for p in positions:
        lines.append("v " + vec(*p))
    for uv in uvs:
        lines.append("vt " + vec(*uv))
    lines.append("usemtl grid")

    def corner(v, t):
        return "%d/%d" % (v, t)

    for j in range(SEGS):
        lines.append("f " + " ".join([
            corner(north, north_uv(j)),
            corner(pos_index(1, j), ring_uv(1, j)),
            corner(pos_index(1, j + 1), ring_uv(1, j + 1)),
        ]))
    for i in range(1, RINGS - 1):
        for j in range(SEGS):
            lines.append("f " + " ".join([
                corner(pos_index(i, j), ring_uv(i, j)),
                corner(pos_index(i + 1, j), ring_uv(i + 1, j)),
                corner(pos_index(i + 1, j + 1), ring_uv(i + 1, j + 1)),
                corner(pos_index(i, j + 1), ring_uv(i, j + 1)),
            ]))
    for j in range(SEGS):
        last = RINGS - 1
        lines.append("f " + " ".join([
            corner(pos_index(last, j), ring_uv(last, j)),
            corner(south, south_uv(j)),
            corner(pos_index(last, j + 1), ring_uv(last, j + 1)),
        ]))
    write_text("uv_sphere.obj", lines)


# ---------------------------------------------------------------------------------------------
# 4. three_materials: a hexagonal prism, caps red, sides alternately green and blue

def make_three_materials():
    mtl = [SOURCE]
    for name, kd in (("red", "0.9 0.1 0.1"), ("green", "0.1 0.8 0.2"), ("blue", "0.15 0.3 0.9")):
        mtl += [
            "newmtl " + name,
            "Ka " + kd,
            "Kd " + kd,
            "Ks 0.5 0.5 0.5",
            "Ns 32",
            "d 1",
            "illum 2",
        ]
    write_text("three_materials.mtl", mtl)

    lines = [
        SOURCE,
        "# A hexagonal prism (radius 1, y from -1 to 1): 12 positions, two hexagon caps (red), six side",
        "# quads alternately green and blue; counter-clockwise from outside; no texture, no vt.",
        "mtllib three_materials.mtl",
    ]
    for y in (1, -1):
        for k in range(6):
            a = math.pi * k / 3
            lines.append("v " + vec(math.cos(a), y, -math.sin(a)))
    lines.append("usemtl red")
    lines.append("f 1 2 3 4 5 6")
    lines.append("f 12 11 10 9 8 7")
    for k in range(6):
        lines.append("usemtl " + ("green" if k % 2 == 0 else "blue"))
        t0, t1 = 1 + k, 1 + (k + 1) % 6
        lines.append("f %d %d %d %d" % (t0 + 6, t1 + 6, t1, t0))
    write_text("three_materials.obj", lines)


# ---------------------------------------------------------------------------------------------
# 5. tiny_texture: one triangle, 1x1 texture

TRIANGLE = [
    "v -1 -1 0",
    "v 1 -1 0",
    "v 0 1 0",
    "vt 0 0",
    "vt 1 0",
    "vt 0.5 1",
]


def make_tiny_texture():
    save_png(Image.new("RGB", (1, 1), (200, 120, 40)), "one_pixel.png")
    write_text("tiny_texture.mtl", textured_material("tiny", "one_pixel.png"))
    write_text("tiny_texture.obj", [
        SOURCE,
        "# One triangle in z = 0, facing +z, textured with a 1x1 image of colour (200, 120, 40).",
        "mtllib tiny_texture.mtl",
    ] + TRIANGLE + [
        "usemtl tiny",
        "f 1/1 2/2 3/3",
    ])


# ---------------------------------------------------------------------------------------------
# 6. ppm_texture: a quad textured with a binary PPM

def make_ppm_texture():
    w = h = 16
    data = bytearray(b"P6\n16 16\n255\n")
    for y in range(h):          # rows top to bottom
        for x in range(w):
            data.extend((16 * x + 8, 16 * y + 8, 64))
    write_bytes("gradient.ppm", bytes(data))
    write_text("ppm_texture.mtl", textured_material("gradient", "gradient.ppm"))
    write_text("ppm_texture.obj", [
        SOURCE,
        "# A square in z = 0 from (-1,-1) to (1,1), facing +z, two triangles, uv 0..1, textured with a P6 PPM.",
        "mtllib ppm_texture.mtl",
        "v -1 -1 0",
        "v 1 -1 0",
        "v 1 1 0",
        "v -1 1 0",
        "vt 0 0",
        "vt 1 0",
        "vt 1 1",
        "vt 0 1",
        "usemtl gradient",
        "f 1/1 2/2 3/3",
        "f 1/1 3/3 4/4",
    ])


# ---------------------------------------------------------------------------------------------
# 7. error cases (README.md gives each one's faulty line)

def make_error_cases():
    # missing_mtl.obj: line 2 names an MTL file that does not exist
    write_text("missing_mtl.obj", [
        SOURCE,
        "mtllib nowhere.mtl",
    ] + TRIANGLE + [
        "usemtl numbers",
        "f 1/1 2/2 3/3",
    ])

    # missing_texture: the MTL's line 6 names a texture that does not exist
    write_text("missing_texture.mtl", textured_material("absent", "absent.png"))
    write_text("missing_texture.obj", [
        SOURCE,
        "mtllib missing_texture.mtl",
    ] + TRIANGLE + [
        "usemtl absent",
        "f 1/1 2/2 3/3",
    ])

    # bad_mtl: line 3 of the MTL has a word where a number belongs
    write_text("bad_mtl.mtl", [
        SOURCE,
        "newmtl bad",
        "Kd 1 one 1",
        "Ka 1 1 1",
    ])
    write_text("bad_mtl.obj", [
        SOURCE,
        "mtllib bad_mtl.mtl",
    ] + TRIANGLE + [
        "usemtl bad",
        "f 1/1 2/2 3/3",
    ])

    # unknown_material.obj: line 9 uses a material numbered_cube.mtl does not define
    write_text("unknown_material.obj", [
        SOURCE,
        "mtllib numbered_cube.mtl",
    ] + TRIANGLE + [
        "usemtl no_such_material",
        "f 1/1 2/2 3/3",
    ])

    # bad_vt_index.obj: line 8's first corner names vt 9, only 3 exist
    write_text("bad_vt_index.obj", [
        SOURCE,
    ] + TRIANGLE + [
        "f 1/9 2/2 3/3",
    ])

    # not_png_texture: the texture is a text file named .png
    write_text("not_a_png.png", [
        "This is a text file, not a PNG image: fxr's tests use it to check that a texture that is not",
        "an image is reported as an error. Written by make_textured.py, CC0-1.0.",
    ])
    write_text("not_png_texture.mtl", textured_material("not_png", "not_a_png.png"))
    write_text("not_png_texture.obj", [
        SOURCE,
        "mtllib not_png_texture.mtl",
    ] + TRIANGLE + [
        "usemtl not_png",
        "f 1/1 2/2 3/3",
    ])

    # truncated_texture: the texture is the first 100 bytes of checker.png
    with open(os.path.join(HERE, "checker.png"), "rb") as f:
        checker = f.read()
    assert len(checker) > 100, "checker.png is too short to truncate"
    write_bytes("truncated.png", checker[:100])
    write_text("truncated_texture.mtl", textured_material("truncated", "truncated.png"))
    write_text("truncated_texture.obj", [
        SOURCE,
        "mtllib truncated_texture.mtl",
    ] + TRIANGLE + [
        "usemtl truncated",
        "f 1/1 2/2 3/3",
    ])


# ---------------------------------------------------------------------------------------------
# spot_grid.png: a UV-space grid for spot.obj (which ships with vt but no texture)

def make_spot_grid():
    size = 256

    def colour(x, y):
        thick = x % 64 in (63, 0, 1) or y % 64 in (63, 0, 1)
        thin = x % 16 == 0 or y % 16 == 0
        if thick:
            return (20, 20, 30)
        if thin:
            return (70, 70, 80)
        # red grows with u (to the right), green with v (upward: v = 0 is the bottom row)
        r = 90 + (165 * x) // (size - 1)
        g = 90 + (165 * (size - 1 - y)) // (size - 1)
        return (r, g, 170)

    save_png(image_from_function(size, size, colour), "spot_grid.png")


def main():
    make_numbered_cube()
    make_checker_plane()   # before make_error_cases: truncated.png is cut from checker.png
    make_uv_sphere()
    make_three_materials()
    make_tiny_texture()
    make_ppm_texture()
    make_error_cases()
    make_spot_grid()


if __name__ == "__main__":
    main()
