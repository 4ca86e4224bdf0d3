#include "scene_file.hpp"

#include <algorithm>
#include <filesystem>
#include <sys/stat.h>

#include "file_io.hpp"
#include "text_lines.hpp"
#include <fxr/fixed.hpp>
#include "options.hpp"
#include <fxr/target.hpp>

namespace fxr::host {
namespace {

constexpr const char* kLineForm = "body PATH [scale S] [at X,Y,Z] [turn DEG] [color RRGGBB]";

bool in_scene(std::int32_t c) { return c >= -kMaxSceneQ16 && c <= kMaxSceneQ16; }

// The settings after PATH on a body line; a failure's problem is the line's usage error.
Result<> parse_settings(std::span<const std::string_view> words, SceneFileBody& body) {
    bool scale = false, at = false, turn = false, color = false;
    for (std::size_t i = 0; i < words.size(); i += 2) {
        const std::string_view key = words[i];
        bool* const seen = key == "scale"   ? &scale
                           : key == "at"    ? &at
                           : key == "turn"  ? &turn
                           : key == "color" ? &color
                                            : nullptr;
        if (seen == nullptr) return fail("unknown setting '" + std::string(key) + "' (a line is: " + kLineForm + ")");
        if (*seen) return fail(std::string(key) + " given twice");
        *seen = true;
        if (i + 1 == words.size()) return fail(std::string(key) + " needs a value");
        const std::string_view value = words[i + 1];
        const auto bad = [&] { return "bad value for " + std::string(key) + ": '" + std::string(value) + "'"; };
        if (key == "scale") {
            const auto s = parse_q16(value);
            if (!s || *s <= 0 || *s > kMaxSceneQ16) return fail(bad() + " (a decimal above 0, at most 1024)");
            body.placement.scale = Q16{*s};
        } else if (key == "turn") {
            const auto degrees = parse_q16(value);
            if (!degrees || *degrees < -3600 * kOneQ16 || *degrees > 3600 * kOneQ16)
                return fail(bad() + " (degrees, -3600 to 3600)");
            body.placement.turn = Q16{*degrees};
        } else if (key == "at") {
            const auto t = parse_vec3(value);
            if (!t || !in_scene(t->x) || !in_scene(t->y) || !in_scene(t->z))
                return fail(bad() + " (X,Y,Z within +-1024)");
            body.placement.offset = *t;
        } else {
            const auto c = parse_color(value);
            if (!c) return fail(bad() + " (RRGGBB in hexadecimal)");
            body.color = *c;
        }
    }
    return {};
}

std::string located(const std::string& file, int line, const std::string& message) {
    return file + ":" + std::to_string(line) + ": " + message;
}

}  // namespace

Result<> parse_scene(std::string_view text, const std::string& file, std::vector<SceneFileBody>& bodies) {
    bodies.clear();
    const std::filesystem::path directory = std::filesystem::path(file).parent_path();
    for (const TextLine& line : text_lines(text)) {
        const int line_number = static_cast<int>(line.number);
        const std::vector<std::string_view> words = words_of(line.text);
        if (words.empty()) continue;
        if (words[0] != "body") {
            return fail(located(file, line_number,
                                "unknown statement '" + std::string(words[0]) + "' (a line is: " + kLineForm + ")"));
        }
        if (words.size() < 2) {
            return fail(located(file, line_number, std::string("body needs a model path (") + kLineForm + ")"));
        }
        if (bodies.size() == kMaxSceneBodies) {
            return fail(located(file, line_number, "more than " + std::to_string(kMaxSceneBodies) + " bodies"));
        }
        SceneFileBody body;
        body.path = std::string(words[1]);
        const std::filesystem::path model(body.path);
        body.model = model.is_absolute() ? body.path : (directory / model).string();
        body.line = line_number;
        if (auto r = parse_settings(std::span(words).subspan(2), body); !r) {
            return fail(located(file, line_number, r.error()));
        }
        bodies.push_back(std::move(body));
    }
    if (bodies.empty()) {
        return fail(file + ": no body in the scene (a line is: " + kLineForm + ")");
    }
    return {};
}

namespace {

// A colour as a material: Ka = Kd = the colour (each channel c / 255, rounded to Q1.15).
Material colour_material(Rgb888 c) {
    const auto k = [](std::uint8_t v) { return Q15{(v * kOneQ15 + 127) / 255}; };
    Material m;
    m.ambient_k = m.diffuse_k = {k(c.r), k(c.g), k(c.b)};
    return m;
}

// Reads and prepares one model; its text is freed on return.
Result<> load_file(const std::string& path, const BodyOptions& options, const TextureOptions& textures,
                   LoadedBody& body) {
    const Result<std::string> text = read_file(path);
    if (!text) return fail(text.error());
    return body.load(*text, path, options, textures);
}

}  // namespace

Result<> LoadedScene::load(const std::string& file, Rgb888 color, const BodyOptions& options,
                           const TextureOptions& textures, bool rgb) {
    const Result<std::string> text = read_file(file);
    if (!text) return fail(text.error());
    if (Result<> r = parse_scene(*text, file, lines_); !r) return r;
    entries_.clear();
    bodies_.clear();
    prepared_.clear();
    for (const SceneFileBody& line : lines_) {
        auto entry = std::make_unique<Entry>();
        // A file listed again (by any name: the same device and inode) shares the body prepared for
        // it first: the options are the scene's, so the body would be the same.
        struct stat info {};
        const bool known = ::stat(line.model.c_str(), &info) == 0;
        for (const Prepared& p : prepared_) {
            if (known && p.device == info.st_dev && p.inode == info.st_ino) entry->placed = p.body;
        }
        if (!entry->placed) {
            auto loaded = std::make_shared<LoadedBody>();
            if (Result<> r = load_file(line.model, options, textures, *loaded); !r) {
                std::string error = std::move(r).error();
                if (error.find(": out of memory") != std::string::npos && !prepared_.empty()) {
                    error += "; the scene's " + std::to_string(prepared_.size()) + " bodies before it hold " +
                             megabytes(held_bytes());
                }
                return fail(located(file, line.line, error));
            }
            loaded->keep_body_only();  // the scene renders it; the preparation's scratch goes (the text is gone)
            prepared_.push_back({known ? info.st_dev : dev_t{}, known ? info.st_ino : ino_t{}, line.model, loaded});
            entry->placed = std::move(loaded);
        }
        const Body& placed = entry->placed->body();
        entry->positions.resize(placed.positions.size());
        if (line.placement.turn.raw % (360 * kOneQ16) != 0) {  // a turned body's normals turn with it
            entry->face_normals.resize(placed.face_normals.size());
            entry->vertex_normals.resize(placed.vertex_normals.size());
        }
        Body arranged{};
        if (arrange_body(placed, line.placement, {entry->positions, entry->face_normals, entry->vertex_normals},
                         arranged) != Status::ok) {
            return fail(located(file, line.line, "the body reaches beyond +-1024 units"));
        }
        const Box3 box = bounding_box_of(arranged.positions);
        entry->palette = make_palette(line.color.value_or(color));
        if (rgb && arranged.materials.empty()) {
            entry->colour = colour_material(line.color.value_or(color));
            arranged.materials = {&entry->colour, 1};
        }
        bodies_.push_back({arranged, box, &entry->palette});
        entries_.push_back(std::move(entry));
    }
    const std::int64_t radius_q16 = scene_bounds(bodies_).radius_q16;
    if (radius_q16 > kMaxSceneQ16) {
        // The radius in units with one decimal, rounded up: "1448.2".
        const std::int64_t tenths = (radius_q16 * 10 + 65535) / 65536;
        const std::string radius = std::to_string(tenths / 10) + "." + std::to_string(tenths % 10);
        const bool one = bodies_.size() == 1;
        return fail(file +
                    (one ? ": the body is too large: the sphere about it"
                         : ": the bodies lie too far apart or are too large: the sphere about them") +
                    " (which sets the depth range) has a radius of " + radius + " units, at most 1024 (" +
                    (one ? "a smaller scale)" : "smaller scales, or the bodies nearer each other)"));
    }
    return {};
}

std::size_t LoadedScene::held_bytes() const {
    std::size_t bytes = 0;
    for (const Prepared& p : prepared_) bytes += p.body->arena_bytes();
    for (const auto& entry : entries_) {
        bytes += entry->positions.size() * sizeof(Vec3q16) +
                 (entry->face_normals.size() + entry->vertex_normals.size()) * sizeof(Vec3q14);
    }
    return bytes;
}

std::vector<const LoadedBody*> LoadedScene::prepared_bodies(std::vector<std::string>& paths) const {
    std::vector<const LoadedBody*> bodies;
    paths.clear();
    for (const Prepared& p : prepared_) {
        bodies.push_back(p.body.get());
        paths.push_back(p.path);
    }
    return bodies;
}

std::vector<std::string> LoadedScene::model_paths() const {
    std::vector<std::string> paths;
    for (const SceneFileBody& line : lines_) paths.push_back(line.model);
    return paths;
}

std::size_t LoadedScene::max_vertices() const {
    std::size_t most = 0;
    for (const SceneBody& b : bodies_) most = std::max(most, b.body.positions.size());
    return most;
}

std::size_t LoadedScene::triangles() const {
    std::size_t sum = 0;
    for (const SceneBody& b : bodies_) sum += b.body.triangles.size();
    return sum;
}

Result<> render_scene_frame(const LoadedScene& scene, const RenderOptions& options, DrawOrder order, bool count_writes,
                            Frame& frame, SceneStats& stats) {
    const std::size_t pixels = static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height);
    frame.width = options.width;
    frame.height = options.height;
    frame.pixels.assign(pixels, 0);
    const std::size_t bodies = scene.bodies().size();
    std::vector<ScreenVertex> screen(scene.max_vertices());
    std::vector<std::uint16_t> intensities(kChannels * scene.max_vertices());  // three with rgb lighting
    std::vector<SceneBodyState> states(bodies);
    std::vector<std::uint32_t> drawing_order(bodies);
    const int band_rows = options.band_rows < options.height ? options.band_rows : options.height;
    const std::size_t target_pixels =
        options.band_rows > 0 ? static_cast<std::size_t>(options.width) * static_cast<std::size_t>(band_rows) : pixels;
    std::vector<std::uint16_t> depth_before(count_writes ? target_pixels : 0);
    const SceneScratch scratch{{screen, intensities}, states, drawing_order, depth_before};
    const Palette palette = make_palette(options.color);
    std::vector<std::uint16_t> depth(target_pixels);
    // RGB lighting: the scene's ka and kd untinted, each body's colour a material of its own.
    Scene lit = options.scene;
    if (lit.lighting.rgb) {
        lit.lighting.ambient_k = same_k(options.given.ambient_k);
        lit.lighting.diffuse_k = same_k(options.given.diffuse_k);
    }
    for (int k = 0; k < options.frames; ++k) {
        Status status;
        if (options.band_rows > 0) {
            std::vector<std::uint16_t> band_pixels(target_pixels);
            Rgb565Target band = rgb565_target(options, palette, band_pixels, depth);
            BandCopy copy{frame.pixels};
            status = render_scene_bands(scene.bodies(), lit, order, scratch, band, band_rows,
                                        {&copy, &BandCopy::deliver}, stats);
        } else {
            Rgb565Target target = rgb565_target(options, palette, frame.pixels, depth);
            target.clear();
            status = render_scene(scene.bodies(), lit, order, scratch, target, stats);
        }
        if (status != Status::ok) return fail(cannot_render(status, lit.camera));
    }
    frame.stats = stats.faces;
    return {};
}

}  // namespace fxr::host
