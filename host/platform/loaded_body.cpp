#include "loaded_body.hpp"

#include <algorithm>
#include <iostream>
#include <iterator>
#include <cstdint>
#include <new>
#include <ostream>

#include "file_io.hpp"
#include "load_messages.hpp"
#include "texture_image.hpp"

namespace fxr::host {
namespace {

std::string with_line(const std::string& source, std::uint32_t line) {
    return line == 0 ? source : source + ":" + std::to_string(line);
}

// "1,234": counts in notes.
std::string grouped(std::uint64_t n) {
    std::string digits = std::to_string(n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

std::string mtl_keyword_list(std::uint32_t bits) {
    std::string list;
    for (int k = 0; k < kMtlKeywords; ++k) {
        if ((bits >> k & 1u) == 0) continue;
        if (!list.empty()) list += ", ";
        list += mtl_keyword_name(static_cast<MtlKeyword>(k));
    }
    return list;
}

}  // namespace

std::string directory_of(const std::string& path) {
    const std::size_t slash = path.rfind('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// A path a file names relative to the file's directory (an absolute one as it is).
static std::string beside(const std::string& file, std::string_view name) {
    if (!name.empty() && name[0] == '/') return std::string(name);
    return directory_of(file) + std::string(name);
}

Result<> LoadedBody::load_libraries(std::string_view text, const std::string& source, const TextureOptions& textures) {
    std::vector<LibraryName> names(material_library_names(text, {}));
    material_library_names(text, names);
    library_names_.clear();
    library_paths_.clear();
    library_texts_.clear();
    library_views_.clear();
    for (const LibraryName& name : names) {
        std::string path = beside(source, name.name);
        Result<std::string> contents = read_file(path);
        const bool found = contents.has_value();
        if (!found && textures.load && textures.decode) {
            return fail(with_line(source, name.line) + ": cannot read material library " + contents.error() +
                        " (--textures off renders without it)");
        }
        if (!found)
            notes_.push_back("material library " + path + " (named on line " + std::to_string(name.line) +
                             ") not found");
        library_names_.emplace_back(name.name);
        library_paths_.push_back(std::move(path));
        library_texts_.push_back(found ? std::move(contents).value() : std::string());
        library_views_.push_back({{}, {}, found});
    }
    // Views into this object's copies: the OBJ text (load_model's) does not outlive the load.
    for (std::size_t k = 0; k < library_views_.size(); ++k) {
        library_views_[k].name = library_names_[k];
        library_views_[k].text = library_texts_[k];
    }
    return {};
}

Result<> LoadedBody::load_textures(const std::string& source, const TextureOptions& options) {
    texture_paths_.clear();
    texels_.clear();
    textures_.clear();
    const auto add = [&](const std::string& path, bool clamp, const std::string& named_by) -> Result<> {
        Result<TextureImage> read = read_texture_image(path);
        if (!read) {
            return fail(named_by + ": cannot read texture " + read.error() +
                        " (--textures off renders without textures)");
        }
        TextureImage& image = *read;
        if (image.alpha_ignored) notes_.push_back("the transparency of texture " + path + " (drawn opaque)");
        if (options.max_side) image = downsampled(image, *options.max_side);
        texture_paths_.push_back(path);
        texels_.push_back(std::move(image.texels));
        const Wrap wrap = options.wrap.value_or(clamp ? Wrap::clamp : Wrap::repeat);
        textures_.push_back(
            {texels_.back(), image.width, image.height, options.sampling.value_or(Sampling::nearest), wrap});
        return {};
    };
    if (!options.load) return {};
    if (!options.decode) {
        for (const TextureRef& ref : report_.textures)
            texture_paths_.push_back(beside(library_paths_[ref.library], ref.path));
        return {};
    }
    if (options.texture) {
        if (Result<> r = add(*options.texture, false, "--texture"); !r) return r;
        if (body_.uvs.empty()) {
            notes_.push_back("--texture " + *options.texture + " (" + source + " has no texture coordinates, vt)");
            return {};
        }
        materials_.assign(body_.materials.begin(), body_.materials.end());
        if (materials_.empty()) materials_.push_back(kDefaultMaterial);
        for (Material& m : materials_) m.texture = 0;
        body_.materials = materials_;
    } else {
        for (const TextureRef& ref : report_.textures) {
            const std::string& library = library_paths_[ref.library];
            if (Result<> r = add(beside(library, ref.path), ref.clamp, with_line(library, ref.line)); !r) return r;
        }
    }
    for (std::size_t k = 0; k < textures_.size(); ++k) textures_[k].texels = texels_[k];
    body_.textures = textures_;
    return {};
}

void LoadedBody::note_unused(const BodyOptions& options, const TextureOptions& textures) {
    const CornerReport& c = report_.corners;
    bool textured = false;
    for (const Material& m : body_.materials) textured = textured || m.texture != kNoTexture;
    if (c.texcoords > 0 && !(textured && textures.load && !body_.uvs.empty())) {
        const char* why = !options.surface    ? "the body drawn in one colour"
                          : !textures.load    ? "--textures off"
                          : body_.uvs.empty() ? "no face corner names one"
                                              : "no material has a texture (map_Kd; --texture FILE gives one)";
        notes_.push_back(grouped(c.texcoords) + " texture coordinates (vt: " + why + ")");
    }
    if (c.normals > 0 && !c.normals_used) {
        notes_.push_back(grouped(c.normals) +
                         " normals (vn: the normals computed from the faces; --normals file uses them)");
    }
    if (c.normals_used && c.corners_without_normal > 0) {
        notes_.push_back(grouped(c.corners_without_normal) + " corners without a vn (their normals computed)");
    }
    if (!body_.uvs.empty() && c.corners_without_uv > 0) {
        notes_.push_back(grouped(c.corners_without_uv) + " corners without a vt (drawn at texture coordinate 0,0)");
    }
    if (c.colored_vertices > 0 && !options.surface) notes_.push_back(grouped(c.colored_vertices) + " vertex colours");
    if (c.colors_clamped > 0)
        notes_.push_back(grouped(c.colors_clamped) + " vertex colour components outside [0, 1] (clamped)");
    const ObjExtras& e = report_.extras;
    if (e.usemtl_unresolved > 0) {
        notes_.push_back(grouped(e.usemtl_unresolved) + " usemtl lines (" +
                         (library_views_.empty() ? "the file names no material library" : "a library not found") + ")");
    }
    // Libraries found and left unread: no usemtl line names a material (the core reads them for usemtl).
    if (options.surface && report_.material_libraries.libraries == 0) {
        for (std::size_t k = 0; k < library_views_.size(); ++k) {
            if (library_views_[k].found)
                notes_.push_back("material library " + library_paths_[k] + " (no usemtl line names its materials)");
        }
    }
    if (e.line_elements > 0) notes_.push_back(grouped(e.line_elements) + " line and point elements (l, p: not drawn)");
    if (e.freeform > 0)
        notes_.push_back(grouped(e.freeform) + " lines of free-form geometry (curv, surf, ...: not drawn)");
    if (e.other > 0)
        notes_.push_back(grouped(e.other) + " lines of unknown keywords (the first on line " +
                         std::to_string(e.first_other_line) + ")");
    if (e.extra_numbers > 0) notes_.push_back(grouped(e.extra_numbers) + " vertices' numbers beyond x y z (w)");
    // A body spanning few steps of Q32.32 after the core's decimal shift (BodyReport::decimal_shift
    // brings its largest coordinate to [1, 10)): a part a micrometre across, a kilometre from the
    // origin. Its placed shape is the rounding of its coordinates. Said below 4096 steps.
    if (!report_.raw_positions.empty()) {
        const Box<std::int64_t, kQ32> box = bounding_box_of(report_.raw_positions);
        const std::int64_t steps = std::max({box.max.x - box.min.x, box.max.y - box.min.y, box.max.z - box.min.z});
        if (steps > 0 && steps < 4096) {
            notes_.push_back("the body's exact coordinates: it spans only " + std::to_string(steps) +
                             " steps of Q32.32 beside its distance from the origin, so its shape is quantised to 1/" +
                             std::to_string(steps) + " of its size (move it near the origin: subtract its centre)");
        }
    }
    if (report_.polygons.unchecked > 0) {
        notes_.push_back(grouped(report_.polygons.unchecked) +
                         " polygons of more than 64 corners (fan-split without a look)");
    }
    const MaterialReport& m = report_.material_libraries;
    if (m.ignored != 0) notes_.push_back("material statements " + mtl_keyword_list(m.ignored));
    if (m.unknown_lines > 0) {
        notes_.push_back(grouped(m.unknown_lines) + " material lines of unknown keywords (the first " +
                         with_line(library_paths_[m.first_unknown_library], m.first_unknown_line) + ")");
    }
    for (const MaterialInfo& info : report_.materials) {
        if (info.clamped > 0) {
            notes_.push_back("material " + std::string(info.name) + "'s " + grouped(info.clamped) +
                             " values beyond their range (" + with_line(library_paths_[info.library], info.line) +
                             ": clamped)");
        }
    }
}

Result<> LoadedBody::load(std::string_view text, const std::string& source, const BodyOptions& options,
                          const TextureOptions& textures) {
    notes_.clear();
    materials_.clear();
    if (options.surface) {
        if (Result<> r = load_libraries(text, source, textures); !r) return r;
    }
    const ObjInput input{text, library_views_};
    const BodyNeeds needs = body_needs(input, options);
    if (needs.status != Status::ok) return fail(source + ": " + status_text(needs.status));
    arena_.reset(new (std::nothrow) std::byte[needs.arena_bytes]);  // default-initialised: not cleared
    arena_bytes_ = arena_ ? needs.arena_bytes : 0;
    if (!arena_) {
        return fail(source + ": out of memory: preparing " + std::to_string(needs.vertices) + " vertices and " +
                    std::to_string(needs.triangles) + " triangles needs " + megabytes(needs.arena_bytes));
    }
    body_bytes_ = needs.body_bytes;
    report_ = prepare_body(input, {arena_.get(), arena_bytes_}, body_, options);
    if (report_.status != Status::ok) return fail(load_error(text, source));
    if (Result<> r = load_textures(source, textures); !r) return r;
    note_unused(options, textures);
    options_ = options;
    split_text_ = report_.corners.split ? std::string(text) : std::string();
    return {};
}

namespace {

// `s` moved from the storage at `from` (of `bytes`) to the same offset at `to`, where it lies in it.
template <typename T>
void rebase(std::span<const T>& s, const std::byte* from, std::size_t bytes, const std::byte* to) {
    const auto at = reinterpret_cast<std::uintptr_t>(s.data()), begin = reinterpret_cast<std::uintptr_t>(from);
    if (s.empty() || at < begin || at >= begin + bytes) return;
    s = {reinterpret_cast<const T*>(to + (at - begin)), s.size()};
}

}  // namespace

void LoadedBody::keep_body_only() {
    // The body's part starts within kAlign (8) bytes of the arena's start; both vectors' storage
    // comes from operator new, aligned alike, so the copy keeps every array's alignment.
    const std::size_t kept = std::min(arena_bytes_, body_bytes_ + 8);
    std::unique_ptr<std::byte[]> smaller(new std::byte[kept]);
    std::copy_n(arena_.get(), kept, smaller.get());
    const std::byte* from = arena_.get();
    const auto move = [&](auto& s) { rebase(s, from, kept, smaller.get()); };
    move(body_.positions);
    move(body_.triangles);
    move(body_.face_normals);
    move(body_.vertex_normals);
    move(body_.two_sided);
    move(body_.neighbours);
    move(body_.uvs);
    move(body_.colors);
    move(body_.face_materials);
    move(body_.materials);
    move(body_.textures);
    move(body_.holes);
    move(body_.hole_vertices);
    move(report_.materials);
    move(report_.textures);
    report_.parts = {};
    report_.raw_positions = {};
    arena_ = std::move(smaller);
    arena_bytes_ = kept;
    split_text_ = std::string();
}

std::string LoadedBody::load_error(std::string_view text, const std::string& source) const {
    if (report_.library != kFromObj) {
        const std::size_t k = report_.library;
        return with_line(library_paths_[k], report_.line) + ": " +
               mtl_problem(report_.status, library_texts_[k], report_.line);
    }
    std::vector<std::string_view> names, texts;  // the found libraries, where usemtl looked
    for (const MaterialLibrary& library : library_views_) {
        if (!library.found) continue;
        names.push_back(library.name);
        texts.push_back(library.text);
    }
    return with_line(source, report_.line) + ": " + obj_problem(report_.status, text, report_.line, names, texts);
}

void print_notes(std::ostream& err, std::string_view program, const std::string& source, const LoadedBody& body) {
    if (body.notes().empty()) return;
    err << program << ": " << source << ": read and not used:";
    const char* separator = " ";
    for (const std::string& note : body.notes()) {
        err << separator << note;
        separator = "; ";
    }
    err << "\n";
}

Result<> load_model(const std::optional<std::string>& path, const BodyOptions& options, LoadedBody& body,
                    std::string& source, const TextureOptions& textures) {
    std::string storage;
    std::string_view text = default_body_text();
    source = kDefaultBodyName;
    if (path && *path == "-") {
        // Standard input (a pipe: `gen_mesh | fxr render -`); material libraries beside the
        // current directory.
        storage.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
        if (std::cin.bad()) return fail(std::string(kStdinName) + ": cannot read standard input");
        text = storage;
        source = kStdinName;
    } else if (path) {
        Result<std::string> file = read_file(*path);
        if (!file) return fail(std::move(file).error());
        storage = std::move(file).value();
        text = storage;
        source = *path;
    }
    return body.load(text, source, options, textures);
}

}  // namespace fxr::host
