// OBJ text to a ready body in storage the program owns: body_needs says how much before any of it
// is used, prepare_body fills it (winding repaired, normals, two-sided flags, shared edges), and a
// scene of our own (two coloured lights, a highlight, Phong shading) renders it into a PPM file:
// the frame of `fxr render MODEL.obj --size 320x240 --eye 0.9,1.2,2.6 --fov 40 --mode phong
// --light -2,3,4:ffdcb4 --sun 1,0.2,-0.5:3c5aff --ambient 255,0.1 --specular 0.5,32 --color ffffff
// --background 181c18`.
//   obj_text MODEL.obj OUT.ppm
#include <cstdio>
#include <vector>

#include <fxr/fxr.hpp>

using namespace fxr::literals;

// The whole file as text, or false.
bool read_text(const char* path, std::vector<char>& text) {
    std::FILE* file = std::fopen(path, "rb");
    if (file == nullptr) return false;
    for (int c; (c = std::fgetc(file)) != EOF;) text.push_back(static_cast<char>(c));
    return std::fclose(file) == 0;
}

int main(int argc, char** argv) {
    if (argc != 3) return std::fprintf(stderr, "usage: obj_text MODEL.obj OUT.ppm\n"), 2;
    std::vector<char> file;
    if (!read_text(argv[1], file)) return std::fprintf(stderr, "cannot read %s\n", argv[1]), 1;
    const std::string_view text(file.data(), file.size());

    // The body, in an arena sized for this text (a board would use a static buffer of the worst case).
    const fxr::BodyNeeds needs = fxr::body_needs(text);
    std::vector<std::byte> arena(needs.arena_bytes);
    fxr::Body body;
    const fxr::BodyReport report = fxr::prepare_body(text, arena, body);
    if (report.status != fxr::Status::ok) {  // a malformed file: where, and what
        return std::fprintf(stderr, "%s:%u: %s\n", argv[1], static_cast<unsigned>(report.line),
                            fxr::status_text(report.status)),
               1;
    }

    fxr::Scene scene;
    scene.camera =
        fxr::look_at({0.9_q16, 1.2_q16, 2.6_q16}, {}, {0_q16, 1_q16, 0_q16}, fxr::Projection::field_of_view(40_q16));
    scene.mode = fxr::ShadeMode::phong;
    fxr::Lighting& light = scene.lighting;
    light.rgb = true;
    light.ambient_k = fxr::same_k(0.1_q15);
    light.specular_k = fxr::same_k(0.5_q15);
    light.shininess = 32;
    light.lights[0] = fxr::point_light({-2_q16, 3_q16, 4_q16}, {255, 220, 180});
    light.lights[1] = fxr::directional_light({1_q16, 0.2_q16, -0.5_q16}, {60, 90, 255});
    light.light_count = 2;

    constexpr int kWidth = 320, kHeight = 240;
    std::vector<std::uint16_t> pixels(kWidth * kHeight), depth(pixels.size());
    std::vector<fxr::ScreenVertex> screen(body.positions.size());
    fxr::Rgb565Target frame{.pixels = pixels, .depth = depth, .width = kWidth, .height = kHeight, .background = 0x18E3};
    frame.clear();
    const fxr::FrameScratch scratch{.screen = screen, .intensity_q8 = {}};
    const fxr::Status status = fxr::render(body, scene, scratch, frame);
    if (status == fxr::Status::storage_too_small) {  // which buffer, and how many entries it needs
        const fxr::StorageShortfall s = fxr::storage_shortfall(body, scene, scratch, frame);
        return std::fprintf(stderr, "cannot render: %s holds %zu entries, needs %zu\n", fxr::storage_name(s.buffer),
                            s.given, s.needed),
               1;
    }
    if (status != fxr::Status::ok) return std::fprintf(stderr, "cannot render: %s\n", fxr::status_text(status)), 1;

    std::FILE* out = std::fopen(argv[2], "wb");
    if (out == nullptr) return std::fprintf(stderr, "cannot write %s\n", argv[2]), 1;
    std::fprintf(out, "P6\n%d %d\n255\n", kWidth, kHeight);
    for (const std::uint16_t p : pixels) {
        const fxr::Rgb888 c = fxr::expand_rgb565(p);
        std::fprintf(out, "%c%c%c", c.r, c.g, c.b);
    }
    return std::fclose(out) == 0 ? 0 : 1;
}
