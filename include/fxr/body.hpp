// A body ready to render, and the one way to make one: from OBJ text, or from positions and faces a
// program already has, into storage the caller provides (an arena of bytes, sized beforehand by
// body_needs). Or bake it on the host (`fxr bake MODEL.obj -o body.hpp`): a header holding a Body
// of constant arrays, for a board that keeps it in flash.
//
// Preparing a body (lab 6.2, 4.4, 4.9, 6.4): polygons split into triangles (concave ones by ear
// clipping), the vertices at equal positions welded where no face shares a vertex, the winding of every part made consistent and closed
// parts turned outward (or the file trusted), the body placed in the work space [-1,1] (centred on
// its bounding box, its longest side scaled to 2), unit face and vertex normals, the faces of open
// parts marked two-sided, and the face across each edge for the wireframe. A body with per-corner
// data (OBJ `vt`, `vn` used, smoothing groups, a crease angle, materials) has a vertex for each
// distinct (position, texture coordinate, normal, material) its corners meet: a position on a
// UV map's seam becomes two or more vertices, once, here.
#pragma once

#include <fxr/config.hpp>  // first: below C++20 it stops with what fxr needs

#include <cstddef>
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include <optional>

#include <fxr/color.hpp>
#include <fxr/fixed.hpp>
#include <fxr/status.hpp>
#include <fxr/surface.hpp>
#include <fxr/vec.hpp>

FXR_BEGIN_NAMESPACE

// Three 0-based vertex indices, counter-clockwise seen from the outside (lab 4.4).
struct Triangle {
    std::uint32_t a, b, c;
    friend constexpr bool operator==(const Triangle&, const Triangle&) = default;
};

// The face across an edge where there is none (Body::neighbours).
inline constexpr std::uint32_t kNoNeighbour = 0xFFFFFFFFu;

// Body::two_sided values, and the holes of nearly closed parts (docs/culling.md).
inline constexpr std::uint8_t kOneSided = 0, kTwoSided = 1, kThroughHole = 2;
inline constexpr std::size_t kMaxHoles = 16;          // holes a body holds: its largest nearly closed parts'
inline constexpr std::size_t kMaxHoleCorners = 1024;  // hole_vertices, all holes together
struct HoleRef {
    std::uint32_t first, count;  // a range of Body::hole_vertices: the corners round one hole
    std::uint32_t part;          // the faces it shows: those of two_sided kThroughHole + part
};

// A body ready to render. Every span refers to storage that outlives the renders: the arena
// prepare_body filled, or a baked header's constant arrays.
struct Body {
    std::span<const Vec3q16> positions;       // placed in [-1,1], Q16.16
    std::span<const Triangle> triangles;      // indices into positions
    std::span<const Vec3q14> face_normals;    // one per triangle, unit, Q1.14 (zero: degenerate face)
    std::span<const Vec3q14> vertex_normals;  // one per vertex, unit, Q1.14 (zero: undefined)
    // One per triangle: kOneSided, or nonzero where a face seen from behind is drawn (lit with its
    // normals turned) instead of culled: the faces of open parts. kTwoSided: always;
    // kThroughHole + p: only where the face's box on the screen meets the box of the corners of
    // one of the holes of part p (holes, below: a nearly closed part, whose insides can be seen
    // through its holes alone).
    // Empty: every face one-sided.
    std::span<const std::uint8_t> two_sided = {};
    // The face across each edge, three per triangle (edge k runs from corner k to corner k + 1), or
    // kNoNeighbour: the wireframe draws an edge two faces share once. Empty: each face its outline.
    std::span<const std::uint32_t> neighbours = {};
    // A sphere holding every position (prepare_body: about their box), for the depth range and the
    // fitted lab projection (scene.hpp) when the scene gives none. The default holds any placed body.
    Bounds bounds = kWorkSpaceBounds;
    // The surface beyond one colour (surface.hpp); every span empty for a body of one colour, which
    // renders as it always has.
    std::span<const TexCoord> uvs = {};   // one per vertex, or empty
    std::span<const Rgb888> colors = {};  // one per vertex (OBJ `v x y z r g b`), or empty
    // One per triangle, into materials; empty: all 0. Gouraud lights a vertex once a frame, with the
    // material of the first face drawn there: a vertex two faces of different materials share is
    // lit with one of them (prepare_body splits such vertices; a body made by hand splits its own).
    std::span<const std::uint8_t> face_materials = {};
    std::span<const Material> materials = {};  // at most kMaxMaterials; empty: none
    std::span<const Texture> textures = {};    // what Material::texture indexes
    // The holes of nearly closed parts (two_sided's kThroughHole + p for part p = HoleRef::part):
    // each hole's corners are a range of hole_vertices, indices into positions.
    std::span<const HoleRef> holes = {};
    std::span<const std::uint32_t> hole_vertices = {};
};

// Whether the body has a surface beyond one colour: vertex colours or materials (texture
// coordinates alone change nothing: a texture comes with a material).
constexpr bool has_surface(const Body& body) { return !body.colors.empty() || !body.materials.empty(); }

// The winding of the faces as given (winding repair): each part (faces joined by shared edges)
// consistently wound and, where closed, turned outward by its signed volume; or the faces as they are.
enum class Winding : std::uint8_t { repair, trust };

// The faces of open (and non-orientable) parts, which can be seen from behind: drawn from both
// sides, or culled from behind like a closed body's.
enum class OpenParts : std::uint8_t { two_sided, one_sided };

// Vertices at equal positions merged into one: when no vertex is a corner of two faces (a mesh
// converted from STL, every triangle with vertices of its own: unwelded, it is as many open parts as
// faces, faceted and two-sided), always, or never (the vertices as given).
enum class Weld : std::uint8_t { if_unshared, always, never };

// The vertex normals: computed from the faces (6.4's average, split by smoothing groups and the
// crease angle), or the file's own `vn` where every corner names one.
enum class Normals : std::uint8_t { computed, file };

// The axis a model's file holds as its up (CAD and scan files are often z-up). Preparation turns it
// to +y, the camera's default up, before placement (6.2), by a rotation that permutes the axes and
// their signs: exact, and the winding kept. z: (x, y, z) -> (x, z, -y); x: (x, y, z) -> (-y, x, z);
// minus_y: (x, -y, -z); minus_z: (x, -z, y); minus_x: (y, -x, z). The file's normals turn with it.
enum class UpAxis : std::uint8_t { y, z, x, minus_y, minus_z, minus_x };
inline constexpr std::array<std::string_view, 6> kUpAxisNames{"y", "z", "x", "-y", "-z", "-x"};

struct BodyOptions {
    Weld weld = Weld::if_unshared;
    Winding winding = Winding::repair;
    OpenParts open = OpenParts::two_sided;
    bool shared_edges = true;  // fill Body::neighbours (12 bytes per triangle), for the wireframe
    Normals normals = Normals::computed;
    // Computed normals: a corner averages only the faces around its position whose normals lie
    // within this angle of its own face's (degrees, (0, 180]), so sharp edges stay sharp; none: all.
    std::optional<Q16> crease{};
    // Computed normals: a corner averages only the faces of its smoothing group (OBJ `s N`), and a
    // face of `s off` keeps its face normal, where the file numbers a group; a file whose `s` lines
    // are all `off` (or that has none) is smoothed whole, as 6.4 does.
    bool smoothing_groups = true;
    // Read texture coordinates (`vt`), vertex colours and materials; off: the body of one colour.
    bool surface = true;
    UpAxis up = UpAxis::y;  // the file's up, turned to +y
};

// A material library (MTL text) an OBJ text's `mtllib` line names, as the caller found it.
struct MaterialLibrary {
    std::string_view name;  // as the mtllib line writes it
    std::string_view text;  // its contents
    bool found = true;      // false: not available; a usemtl naming none of the found libraries'
                            // materials then draws its faces with kDefaultMaterial (reported)
};

// OBJ text and the material libraries its `mtllib` lines name (in any order; looked up by name), at
// most kMaxLibraries of them (more: too_many_materials).
inline constexpr std::size_t kMaxLibraries = 0xFFFF;  // indexed 0 .. 0xFFFE, below kFromObj
struct ObjInput {
    std::string_view obj;
    std::span<const MaterialLibrary> libraries = {};
};

// The libraries an OBJ text's `mtllib` lines name, in order (a line may name several), for the
// caller to read: writes at most out.size() and returns how many there are.
struct LibraryName {
    std::string_view name;
    std::uint32_t line;  // the mtllib line
};
std::size_t material_library_names(std::string_view obj_text, std::span<LibraryName> out);

// How much storage prepare_body needs for an input, known before any is used.
struct BodyNeeds {
    Status status = Status::ok;   // too_many_vertices / too_many_faces beyond 2^32 - 2, else ok
    std::uint32_t vertices = 0;   // an upper bound for OBJ text (exact when it parses)
    std::uint32_t triangles = 0;  // likewise; faces of n corners count n - 2
    std::size_t arena_bytes = 0;  // all of it: the body's arrays, then the scratch
    std::size_t body_bytes = 0;   // the first body_bytes of the arena, which the body keeps
};

// For OBJ text (count_obj's quick scan; with its material libraries), or for a mesh of `vertices`
// and `triangles`.
BodyNeeds body_needs(std::string_view obj_text, const BodyOptions& options = {});
BodyNeeds body_needs(const ObjInput& input, const BodyOptions& options = {});
BodyNeeds body_needs(std::size_t vertices, std::size_t triangles, const BodyOptions& options = {});

// A mesh a program already has: positions in any unit (placement scales them into [-1,1]).
struct Mesh {
    std::span<const Vec3q16> positions;
    std::span<const Triangle> triangles;
};

// How a part of the mesh faces (its signed volume's sign, in its consistent winding before any
// outward turn); undefined for open or non-orientable parts, where it depends on the origin.
enum class VolumeSign : std::uint8_t { positive, negative, zero, undefined };

// One part: faces joined by edges two of them share (winding repair's unit).
struct WindingPart {
    std::uint32_t first_face;  // the lowest face index of the part
    std::uint32_t faces;
    std::uint32_t zero_area_faces;
    std::uint32_t boundary_edges;      // edges used by one face of the part
    std::uint32_t nonmanifold_edges;   // edges of the part used by three or more faces of the mesh
    std::uint32_t inconsistent_edges;  // edges two faces of the part use in the same direction even
                                       // after the consistent orientation: nonzero = not orientable
    std::uint32_t disagreeing_faces;   // faces of the input against the part's majority winding
    std::uint32_t flipped_faces;       // faces repair turns over
    VolumeSign volume;
    bool closed;
    bool orientable;
};

// The mesh's parts, summed.
struct WindingReport {
    std::uint32_t triangles;
    std::uint32_t parts;
    std::uint32_t closed_parts;
    std::uint32_t nonorientable_parts;
    std::uint32_t inward_parts;          // closed orientable parts with a negative volume (turned over)
    std::uint32_t mixed_parts;           // orientable parts whose faces disagree in the input
    std::uint32_t repeated_index_faces;  // degenerate: a corner index repeated (in no part)
    std::uint32_t zero_area_faces;       // degenerate: three distinct, collinear corners
    std::uint32_t boundary_edges;        // summed over parts
    std::uint32_t nonmanifold_edges;     // edges of the mesh used by three or more faces
    std::uint32_t inconsistent_edges;    // summed over parts
    std::uint32_t flipped_faces;         // faces repair turns over (or would, under Winding::trust)
};

// The faces of OBJ text with four or more corners, and how they were split into triangles. Convex
// ones are fan-split (c0, ck, ck+1); concave ones are ear-clipped in their plane, so that no
// triangle fills a notch.
struct PolygonReport {
    std::uint32_t polygons = 0;    // faces of four or more corners
    std::uint32_t concave = 0;     // ear-clipped
    std::uint32_t non_simple = 0;  // two edges cross: fan-split
    std::uint32_t flat = 0;        // zero area, every corner on a line: fan-split
    std::uint32_t unchecked = 0;   // more than 64 corners: fan-split without a look
};

// What welding did: the vertices before and after (equal when nothing was merged or none asked).
struct WeldReport {
    bool welded = false;    // the vertices were welded (Weld::always, or if_unshared on an unshared mesh)
    bool unshared = false;  // no vertex was a corner of two faces before (looked at unless Weld::never)
    std::uint32_t vertices_before = 0;
    std::uint32_t vertices_after = 0;
};

// Per-corner data of OBJ text, and how it split the vertices.
struct CornerReport {
    std::uint32_t texcoords = 0;               // vt lines
    std::uint32_t normals = 0;                 // vn lines
    std::uint32_t colored_vertices = 0;        // v lines with a colour (x y z r g b)
    std::uint32_t colors_clamped = 0;          // colour components outside [0, 1], clamped
    bool smoothing_groups = false;             // `s N` lines numbered a group, and BodyOptions::smoothing_groups
    bool uvs_used = false;                     // every corner names a vt: Body::uvs filled
    bool normals_used = false;                 // Normals::file and every corner names a vn
    std::uint32_t corners_without_uv = 0;      // corners that name no vt in a body that has some
    std::uint32_t corners_without_normal = 0;  // Normals::file: corners that name no vn (computed there)
    std::uint32_t vertices_before = 0;         // positions after welding
    std::uint32_t vertices_after = 0;          // the body's vertices: the positions split by their corners
    bool split = false;                        // the body's vertices were made from the corners (texture
                                               // coordinates, file normals, smoothing groups, a crease or
                                               // materials): their order is not the file's
};

// What OBJ text holds that the body does not use.
struct ObjExtras {
    std::uint32_t line_elements = 0;  // `l` and `p` lines (polylines, points): not drawn
    std::uint32_t freeform = 0;       // free-form geometry (vp, cstype, curv, surf, ...): not drawn
    std::uint32_t other = 0;          // lines of keywords OBJ does not define
    std::uint32_t first_other_line = 0;
    std::uint32_t usemtl_unresolved = 0;  // usemtl lines without a found library that defines the name
    std::uint32_t extra_numbers = 0;      // v lines with 4, 5 or 7+ numbers (w, ...): the extra ignored
};

// A material as a library defines it, with the faces that use it.
inline constexpr std::uint16_t kFromObj = 0xFFFF;  // BodyReport::library of an error in the OBJ text
struct MaterialInfo {
    std::string_view name;  // into the library's text
    std::uint16_t library;  // index into ObjInput::libraries; kFromObj for the default material
    std::uint32_t line;     // its newmtl line
    std::uint32_t faces;    // triangles of it
    std::uint32_t clamped;  // values beyond their range (Ka/Kd/Ks outside [0, 1], Ns beyond 1024), clamped
};
// A texture a material names (map_Kd), for the caller to load into Body::textures in this order.
struct TextureRef {
    std::string_view path;  // as the map_Kd line writes it (options removed), into the library's text
    std::uint16_t library;
    std::uint32_t line;
    bool clamp;  // `-clamp on`
};
// Keywords of MTL text read and not used (MaterialReport::ignored, a bit each).
enum class MtlKeyword : std::uint8_t {
    d,
    tr,
    illum,
    ni,
    ke,
    tf,
    map_ka,
    map_ks,
    map_ns,
    map_d,
    bump,
    disp,
    decal,
    refl,
    pbr,
    texture_option
};
inline constexpr int kMtlKeywords = 16;
constexpr const char* mtl_keyword_name(MtlKeyword k) {
    constexpr const char* names[kMtlKeywords] = {"d",
                                                 "Tr",
                                                 "illum",
                                                 "Ni",
                                                 "Ke",
                                                 "Tf",
                                                 "map_Ka",
                                                 "map_Ks",
                                                 "map_Ns",
                                                 "map_d",
                                                 "bump",
                                                 "disp",
                                                 "decal",
                                                 "refl",
                                                 "Pr/Pm/Ps/Pc (PBR)",
                                                 "texture option"};
    return names[static_cast<int>(k)];
}
struct MaterialReport {
    std::uint32_t libraries = 0;  // found and read
    std::uint32_t materials = 0;  // defined in them
    std::uint32_t ignored = 0;    // MtlKeyword bits
    std::uint32_t ignored_lines = 0;
    std::uint32_t unknown_lines = 0;  // keywords MTL does not define
    std::uint32_t first_unknown_line = 0;
    std::uint16_t first_unknown_library = 0;
};

struct BodyReport {
    Status status = Status::ok;        // ok, an OBJ or MTL error, bad_index, zero_extent, no_faces,
                                       // storage_too_small (the arena is below body_needs), out_of_range
    std::uint32_t line = 0;            // OBJ text: the 1-based line of the error; 0 where none applies
    std::uint16_t library = kFromObj;  // the error's text: the OBJ, or ObjInput::libraries[library]
    WindingReport winding{};
    PolygonReport polygons{};  // OBJ text only
    WeldReport weld{};
    CornerReport corners{};  // OBJ text only
    ObjExtras extras{};      // OBJ text only
    MaterialReport material_libraries{};
    // With the body (in the arena's body part, which it keeps): the body's materials (index k is
    // Body::materials[k]) and the textures they name (Material::texture indexes them).
    std::span<const MaterialInfo> materials = {};
    std::span<const TextureRef> textures = {};
    // In the arena after the body's bytes, valid until that part of it is used again: the parts
    // (one each, in the order of their first faces) and the positions as read (OBJ text: Q32.32),
    // welded where the body is.
    std::span<const WindingPart> parts = {};
    std::span<const Vec3q32> raw_positions = {};
    // raw_positions are the file's coordinates times 10^decimal_shift: 0, except for a body whose
    // coordinates all lie below 10^-4 or reach 2^30, read from its exact decimals moved so that
    // the largest lies in [1, 10) (a body of 1e-12 is placed as one of 1; docs/api.md).
    std::int64_t decimal_shift = 0;
};

// Prepares `body` from OBJ text (`v` and `f` lines; see docs/api.md for the accepted forms) or
// from a mesh, in `arena` (at least body_needs(...).arena_bytes; any alignment). On an error `body`
// is left empty and the report says what and, for text, where.
BodyReport prepare_body(std::string_view obj_text, std::span<std::byte> arena, Body& body,
                        const BodyOptions& options = {});
BodyReport prepare_body(const ObjInput& input, std::span<std::byte> arena, Body& body, const BodyOptions& options = {});
BodyReport prepare_body(const Mesh& mesh, std::span<std::byte> arena, Body& body, const BodyOptions& options = {});

FXR_END_NAMESPACE
