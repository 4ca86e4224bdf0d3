#!/usr/bin/env python3
"""Writes the seeds of fuzz_pipeline (corpus/pipeline): OBJ text followed by the scene's choices in
the layout FuzzedDataProvider reads them (from the input's end, each value's bytes most significant
first), in the order of pipeline_options in fuzz_pipeline.cpp. Run from the repository:
    tests/fuzz/make_pipeline_seeds.py
"""
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
MODELS = ROOT / "tests/data/models"
OUT = ROOT / "tests/fuzz/corpus/pipeline"
ONE_Q16, ONE_Q15, MAX_SCENE = 1 << 16, 1 << 15, 1024 << 16
MIN_FOV, MAX_SIDE, MAX_LIGHTS, MAX_SHININESS = 1 << 12, 4096, 8, 1024
MAX_TEXCOORD = 32767 << 16
USES = {"lit": 0, "unlit": 1, "off": 2}


class Choices:
    """The bytes FuzzedDataProvider::ConsumeIntegralInRange(lo, hi) reads back as each value."""

    def __init__(self):
        self.read = bytearray()  # in the order read: from the input's last byte backwards

    def value(self, v, lo, hi, size=4):
        assert lo <= v <= hi, (v, lo, hi)
        span, n = hi - lo, 0
        while n < size and span >> (8 * n) > 0:
            n += 1
        self.read += (v - lo).to_bytes(n, "big") if n else b""

    def flag(self, b):
        self.value(1 if b else 0, 0, 255, 1)

    def coordinate(self, q16):  # coordinate(): near the body, +-8 units
        self.value(2, 0, 7)
        self.value(q16, -8 * ONE_Q16, 8 * ONE_Q16)

    def point(self, p):
        for c in p:
            self.coordinate(round(c * ONE_Q16))

    def up_to(self, v, top):
        self.value(v, 0, top + top // 64 + 1)

    def coefficients(self, k):  # one coefficient for all three channels
        self.flag(True)
        self.up_to(round(k * ONE_Q15), ONE_Q15)

    def levels(self, rgb):
        for c in rgb:
            self.value(c, 0, 255)

    def tail(self):
        return bytes(reversed(self.read))


def seed(text, mode=2, cull=0, trust=False, one_sided=False, weld=0, shared_edges=True, perspective=False,
         eye=(2, 1.5, 3), target=(0, 0, 0), up=(0, 1, 0), projection=("fitted",), size=(32, 24), band_rows=5,
         rgb=False, frame_max=False, ambient=((255, 255, 255), 0.2), diffuse_k=0.8, specular=None, distance=None,
         lights=((False, (-2, 4, 5), (255, 255, 255)),), surface=0xE8B06A, background=0x1C222E,
         bodies=((1, (0, 0, 0)),), as_given=False, count_writes=False, orbit_degrees=None, textures_use="lit",
         texture_perspective=True, plan=None, file_normals=False, crease=None, smoothing_groups=True):
    c = Choices()
    c.flag(trust)
    c.flag(one_sided)
    c.value(weld, 0, 2)
    c.flag(shared_edges)
    c.value(mode, 0, 3)
    c.value(cull, 0, 2)
    c.flag(perspective)
    c.point(eye)
    c.point(target)
    c.point(up)
    if projection[0] == "fitted":
        c.value(0, 0, 2)
    elif projection[0] == "window":
        c.value(1, 0, 2)
        c.value(round(projection[1] * ONE_Q16), -1, MAX_SCENE + 1)
    else:
        c.value(2, 0, 2)
        c.value(round(projection[1] * ONE_Q16), MIN_FOV - 1, 180 * ONE_Q16)
    width, height = size
    if width > 64 or height > 64:
        c.value(0, 0, 15)
        c.value(width, 1, MAX_SIDE)
        c.value(height, 1, 3)
    else:
        c.value(1, 0, 15)
        c.value(width, 1, 64)
        c.value(height, 1, 64)
    c.value(min(band_rows, height), 1, height)
    c.flag(rgb)
    c.flag(frame_max)
    c.levels(ambient[0])
    c.coefficients(ambient[1])
    c.coefficients(diffuse_k)
    if specular is None:
        c.flag(True)  # no specular term
        c.up_to(1, MAX_SHININESS)
    else:
        c.flag(False)
        c.coefficients(specular[0])
        c.up_to(specular[1], MAX_SHININESS)
    c.flag(distance is not None)
    if distance is not None:
        c.up_to(round(distance * ONE_Q16), MAX_SCENE)
    c.value(len(lights), 0, MAX_LIGHTS)
    for directional, where, level in lights:
        c.flag(directional)
        c.point(where)
        c.levels(level)
    c.value(surface, 0, 2**32 - 1)
    c.value(background, 0, 2**32 - 1)
    c.value(len(bodies), 1, 4)
    for scale, offset in bodies:
        c.flag(False)  # a scale of 1/16 .. 4
        c.value(round(scale * ONE_Q16), ONE_Q16 // 16, 4 * ONE_Q16)
        c.point(offset)
    c.flag(as_given)
    c.flag(count_writes)
    c.flag(orbit_degrees is not None)
    if orbit_degrees is not None:
        c.value(round(orbit_degrees * ONE_Q16), -2**31, 2**31 - 1)
    c.value(USES[textures_use], 0, 2)
    c.flag(not texture_perspective)
    surface_plan(c, plan)
    c.flag(file_normals)
    c.flag(crease is not None)
    if crease is not None:
        c.value(1, 0, 15)
        c.value(round(crease * ONE_Q16), 0, 180 * ONE_Q16)
    c.flag(not smoothing_groups)
    return text.encode() + c.tail()


def surface_plan(c, plan):
    """surface_plan() of fuzz_pipeline.cpp: None (the body as the text gives it), or a dict of
    textures [(width, height, bilinear, clamp)], materials [(ka, kd, (ks, n) or None, texture index
    or -1)], colors, face_materials, uvs (reach in units: 1 for [0, 1]), seed."""
    c.flag(plan is not None)
    if plan is None:
        return
    textures = plan["textures"]
    c.value(len(textures), 0, 3)
    for width, height, bilinear, clamp in textures:
        c.value(0 if width == 0 else 1, 0, 15)
        c.value(width, 0 if width == 0 else 1, 64)
        c.value(height, 1, 64)
        c.flag(bilinear)
        c.flag(clamp)
    c.value(len(plan["materials"]), 1, 4)
    for ka, kd, specular, texture in plan["materials"]:
        c.coefficients(ka)
        c.coefficients(kd)
        c.flag(specular is not None)
        if specular is not None:
            c.coefficients(specular[0])
            c.value(specular[1], 0, MAX_SHININESS)
        c.value(texture, -1, len(textures))
    c.flag(plan.get("colors", False))
    c.flag(plan.get("face_materials", False))
    if plan.get("face_materials", False):
        c.value(0 if plan.get("bad_face_material", False) else 1, 0, 31)
    c.value(0 if plan.get("uvs", 1) is None else 1, 0, 7)
    reach = plan.get("uvs", 1) or 1
    if reach == 1:
        c.value(3, 0, 3)
    elif reach == 4:
        c.value(0, 0, 3)
    else:
        c.value(1, 0, 3)
        c.value(reach * ONE_Q16, 1, MAX_TEXCOORD)
    c.value(plan.get("seed", 1), 0, 2**32 - 1)


def model(name):
    return (MODELS / name).read_text()


def with_choices(old_seed, split):
    """A seed of the layout before the texture and normal choices (the fuzzer's own findings): its
    OBJ text (the first `split` bytes), the new choices' defaults (textures lit, perspective, no
    surface of the fuzzer's, computed normals, no crease, smoothing groups), then its choices as
    they were."""
    return old_seed[:split] + bytes(6) + old_seed[split:]


# An open part: a square of two faces.
SQUARE = "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3\nf 1 3 4\n"

SEEDS = {
    # The old 52-byte header seeds, converted.
    "eye_inside": seed(model("fer/kocka.obj"), mode=0, cull=2, eye=(0, 0, 0), target=(0, 0, 1),
                       projection=("fov", 90), size=(24, 24)),
    "kocka_flat_screen": seed(model("fer/kocka.obj"), mode=1, cull=1, eye=(3, 2, 2), size=(32, 24)),
    "teddy_like_gouraud": seed(model("real/icosahedron.obj"), mode=2, cull=0, eye=(1, 0, 3), size=(40, 40)),
    "tetra_wire_none_fov": seed(model("fer/tetrahedron.obj"), mode=0, cull=2, eye=(0, 2, 2), projection=("fov", 60),
                                size=(47, 31)),
    # The lighting model: Phong, RGB, eight lights, specular n = 1024, the distance term, frame-max.
    "phong_rgb_eight_lights": seed(model("real/icosahedron.obj"), mode=3, rgb=True, size=(40, 32), band_rows=7,
                                   specular=(0.9, 1024), distance=0.5, frame_max=True,
                                   lights=tuple((k % 2 == 1, (k - 4, 4 - k, 3), (255 - 20 * k, 30 * k, 128))
                                                for k in range(8))),
    "gouraud_perspective_window": seed(model("made/star_prism.obj"), mode=2, perspective=True, eye=(0.5, 1, 2.5),
                                       projection=("window", 1.25), specular=(0.5, 20), size=(48, 40), band_rows=1),
    "flat_distance_sun": seed(model("fer/tetrahedron.obj"), mode=1, cull=1, distance=2, band_rows=3, orbit_degrees=-37.5,
                              lights=((True, (1, 1, 1), (200, 220, 255)), (False, (0, -3, 2), (90, 90, 90)))),
    # Open parts: two-sided (drawn from behind), one-sided, the file's winding trusted; no lights.
    "open_square_two_sided": seed(SQUARE, mode=2, eye=(0.5, -0.5, -3), size=(24, 24), band_rows=4),
    "open_square_one_sided_trust": seed(SQUARE, mode=3, trust=True, one_sided=True, weld=1, eye=(0.5, -0.5, -3),
                                        lights=(), size=(24, 24)),
    # A wide frame, a few rows high, in bands of one row; wire without shared edges.
    "wide_wire_no_shared_edges": seed(model("fer/kocka.obj"), mode=0, shared_edges=False, weld=2, size=(300, 3),
                                      band_rows=1),
    # A scene of four bodies, scaled and moved, one out of view (minimax skipping), in the file's order.
    "scene_four_bodies": seed(model("real/icosahedron.obj"), mode=2, eye=(0, 1, 6), projection=("fov", 40),
                              size=(48, 32), band_rows=6,
                              bodies=((1, (-1.5, 0, 0)), (0.5, (1.5, 0, 0)), (0.25, (0, 1, 1)), (2, (8, 0, -2))),
                              as_given=True, count_writes=True),
    # Surfaces: textures of sizes powers of two and not, each sampling and wrap, materials textured
    # and coloured, vertex colours, face materials, texture coordinates within [0, 1], +-4 and +-32767
    # units; lit, unlit, off; perspective and screen-linear; an invalid texture (bad_texture).
    "textured_cube_gouraud": seed(model("fer/kocka.obj"), mode=2, size=(40, 32), band_rows=3,
                                  plan={"textures": [(8, 8, False, False), (5, 3, True, True)],
                                           "materials": [(0.2, 0.8, None, 0), (1, 1, (0.5, 16), 1), (0.5, 0.25, None, -1)],
                                           "colors": True, "face_materials": True, "uvs": 4, "seed": 1234}),
    "textured_far_uvs_phong_rgb": seed(model("real/icosahedron.obj"), mode=3, rgb=True, specular=(0.4, 12), size=(48, 40),
                                       band_rows=7, plan={"textures": [(64, 64, True, False)],
                                                             "materials": [(1, 1, None, 0)], "uvs": 32767, "seed": 99}),
    "textured_unlit_flat_bands": seed(model("real/icosahedron.obj"), mode=1, size=(32, 32), band_rows=1, textures_use="unlit",
                                      plan={"textures": [(3, 64, False, True)],
                                               "materials": [(1, 1, None, 0), (0.9, 0.1, None, -1)], "face_materials": True,
                                               "seed": 7}),
    "textured_linear_wire": seed(model("fer/kocka.obj"), mode=0, texture_perspective=False, eye=(0.5, 0.8, 1.6),
                                 plan={"textures": [(1, 1, True, True)], "materials": [(1, 1, None, 0)], "seed": 3}),
    "textured_linear_gouraud_near": seed(model("fer/kocka.obj"), mode=2, texture_perspective=False, eye=(0.5, 0.8, 1.6),
                                         size=(64, 64), band_rows=9,
                                         plan={"textures": [(17, 33, True, False)], "materials": [(1, 1, None, 0)],
                                                  "uvs": 4, "seed": 5}),
    "textured_off_colours": seed(model("real/icosahedron.obj"), mode=2, textures_use="off",
                                 plan={"textures": [(8, 8, False, False)], "materials": [(1, 1, None, 0), (0.3, 0.6, None, -1)],
                                          "colors": True, "face_materials": True, "seed": 11}),
    "textured_bad_texture": seed(model("fer/kocka.obj"), mode=2,
                                 plan={"textures": [(0, 4, False, False)], "materials": [(1, 1, None, 0)], "seed": 13}),
    "textured_bad_face_material": seed(model("fer/kocka.obj"), mode=1,
                                       plan={"textures": [], "materials": [(1, 1, None, -1)], "face_materials": True,
                                                "bad_face_material": True, "seed": 17}),
    # The text's own texture coordinates, no materials: a surface of texture coordinates alone.
    "text_vt_only": seed(model("textured/tiny_texture.obj"), mode=2, eye=(0, 0, 3)),
    # The normals: the file's vn, a crease angle, smoothing groups off and on.
    "file_normals_phong": seed(model("textured/smoothing-group-two-squares.obj").replace("#vn", "vn"), mode=3,
                               file_normals=True, eye=(0.5, 0.5, 3)),
    "crease_30_gouraud": seed(model("made/star_prism.obj"), mode=2, crease=30, eye=(0.5, 1, 2.5)),
    "groups_off_gouraud": seed(model("textured/smoothing-group-two-squares.obj"), mode=2, smoothing_groups=False,
                               eye=(0.5, 0.5, 3)),
}

# The fuzzer's findings in the layout before the texture choices, and where their OBJ text ends.
FINDINGS = {"minimax_longest_focal": 83, "regression-sliver-span-step-overflow": 453}


def main(convert_findings=False):
    OUT.mkdir(parents=True, exist_ok=True)
    for name, data in SEEDS.items():
        (OUT / name).write_bytes(data)
        print(f"{OUT / name}: {len(data)} bytes")
    if convert_findings:  # once, when the texture choices were added
        for name, split in FINDINGS.items():
            (OUT / name).write_bytes(with_choices((OUT / name).read_bytes(), split))
            print(f"{OUT / name}: converted")


if __name__ == "__main__":
    import sys
    main(convert_findings="--convert-findings" in sys.argv)
