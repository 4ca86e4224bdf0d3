// libFuzzer target: the MTL reader (src/mesh/mtl_parse.hpp) on arbitrary bytes, and the same text as
// the material library of a small OBJ through prepare_body. Besides the sanitizers' checks:
//   - parse_mtl into the storage count_mtl sized stores at most that many materials, all of them
//     when it succeeds; its status is one the reader documents, with a line within the text on an
//     error and 0 on success; too_many_materials only for a storage smaller than count_mtl's;
//   - every stored material: a name and a map_Kd file within the text, its library's index, its
//     newmtl line, lines in increasing order, Ka / Kd / Ks in [0, 1], Ns within 0 .. kMaxShininess,
//     no texture index (prepare_body numbers them), a texture line where it names a file;
//   - the report: only known MtlKeyword bits, a first unknown line (and library) exactly where
//     unknown lines were counted;
//   - the same result, materials and report from a second parse, and from a storage one smaller the
//     same materials as far as it holds (then too_many_materials, or the same earlier error);
//   - prepare_body of an OBJ naming the library and its first materials: ok, or the library's error
//     (library 0, the same line as parse_mtl's), or unknown_material where it names none of them;
//     on success every face of one of the body's materials, each texture index in range and every
//     texture path within the library's text;
//   - the loader's message for an error (mtl_problem): one line, of a bounded length; text_line of
//     the error's line within the text.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "load_messages.hpp"
#include "mesh/mtl_parse.hpp"

namespace {

using namespace fxr;

constexpr std::uint16_t kLibrary = 7;  // any index: the reader only records it

// A broken check names its line, then aborts (a crash libFuzzer reports).
void check(bool holds, int line = __builtin_LINE()) {
    if (holds) return;
    std::fprintf(stderr, "check failed: %s:%d\n", __FILE__, line);
    std::abort();
}

bool within(std::string_view part, std::string_view text) {
    return part.data() >= text.data() && part.data() + part.size() <= text.data() + text.size();
}
bool coefficients_in_range(const ChannelK& k) {
    for (const Q15 c : k) {
        if (c.raw < 0 || c.raw > kOneQ15) return false;
    }
    return true;
}

// Lines as text_lines.hpp counts them: at most one per LF or CR, and one more.
std::uint32_t line_bound(std::string_view text) {
    std::uint32_t ends = 1;
    for (const char c : text) ends += c == '\n' || c == '\r' ? 1 : 0;
    return ends;
}

bool same_material(const MtlMaterial& a, const MtlMaterial& b) {
    return a.name == b.name && a.line == b.line && a.library == b.library && a.material == b.material &&
           a.texture == b.texture && a.texture_line == b.texture_line && a.texture_clamp == b.texture_clamp &&
           a.clamped == b.clamped;
}
bool same_report(const MaterialReport& a, const MaterialReport& b) {
    return a.ignored == b.ignored && a.ignored_lines == b.ignored_lines && a.unknown_lines == b.unknown_lines &&
           a.first_unknown_line == b.first_unknown_line && a.first_unknown_library == b.first_unknown_library;
}

void check_result(std::string_view text, const MtlResult& r, std::span<const MtlMaterial> out,
                  const MaterialReport& report) {
    check(r.count <= out.size());
    const bool documented = r.status == Status::ok || r.status == Status::bad_number ||
                            r.status == Status::number_out_of_range || r.status == Status::bad_statement ||
                            r.status == Status::too_many_materials;
    check(documented);
    check(r.status == Status::ok ? r.line == 0 : r.line >= 1 && r.line <= line_bound(text));
    std::uint32_t previous_line = 0;
    for (const MtlMaterial& m : out.first(r.count)) {
        check(!m.name.empty() && within(m.name, text));
        check(m.library == kLibrary && m.line > previous_line && m.line <= line_bound(text));
        previous_line = m.line;
        check(coefficients_in_range(m.material.ambient_k) && coefficients_in_range(m.material.diffuse_k) &&
              coefficients_in_range(m.material.specular_k));
        check(m.material.shininess >= 0 && m.material.shininess <= kMaxShininess);
        check(m.material.texture == kNoTexture);
        if (!m.texture.empty())
            check(within(m.texture, text) && m.texture_line >= m.line && m.texture_line <= line_bound(text));
    }
    check(report.ignored >> kMtlKeywords == 0);
    check((report.unknown_lines > 0) == (report.first_unknown_line > 0));
    if (report.unknown_lines > 0)
        check(report.first_unknown_library == kLibrary && report.first_unknown_line <= line_bound(text));
}

// The library as an OBJ's `mtllib`, its first three materials' names used (a name is the rest of
// its newmtl line: one without blanks or line ends round-trips through usemtl), and a fourth name
// no library defines where the text asks for it.
void check_prepare(std::string_view text, const MtlResult& parsed, std::span<const MtlMaterial> materials) {
    std::string obj = "mtllib fuzz.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvt 1 0\nvt 0 1\n";
    std::size_t used = 0;
    for (const MtlMaterial& m : materials.first(parsed.status == Status::ok ? parsed.count : 0)) {
        if (used == 3) break;
        if (m.name.find_first_of(" \t\r\n\\#\v\f") != std::string_view::npos) continue;
        obj += "usemtl " + std::string(m.name) + "\nf 1/1 2/2 3/3\n";
        ++used;
    }
    // No usemtl: the libraries are not read (a body of one colour). A name no library defines
    // (unless this one does) makes them read.
    constexpr std::string_view kProbe = "fuzz_material_no_library_defines";
    if (used == 0) obj += "usemtl " + std::string(kProbe) + "\n";
    obj += "f 1/1 3/3 4/2\n";
    const MaterialLibrary library{"fuzz.mtl", text, true};
    const ObjInput input{obj, {&library, 1}};
    const BodyNeeds needs = body_needs(input);
    check(needs.status == Status::ok);
    std::vector<std::byte> arena(needs.arena_bytes);
    Body body{};
    const BodyReport report = prepare_body(input, arena, body);
    if (parsed.status != Status::ok) {
        check(report.status == parsed.status && report.library == 0 && report.line == parsed.line);
        return;
    }
    if (report.status == Status::unknown_material) {
        check(used == 0 && report.library == kFromObj && report.line == 9);
        return;
    }
    check(report.status == Status::ok);
    check(body.materials.size() <= used + 1 && report.materials.size() == body.materials.size());
    check(report.textures.size() <= body.materials.size());
    for (const std::uint8_t m : body.face_materials) check(m < body.materials.size());
    for (const Material& m : body.materials) check(m.texture == kNoTexture || m.texture < report.textures.size());
    for (const TextureRef& t : report.textures) check(!t.path.empty() && within(t.path, text) && t.library == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const std::uint32_t count = count_mtl(text);
    std::vector<MtlMaterial> out(count);
    MaterialReport report{};
    const MtlResult result = parse_mtl(text, kLibrary, out, report);
    check_result(text, result, out, report);
    check(result.status != Status::too_many_materials);  // count_mtl sized it
    if (result.status == Status::ok) check(result.count == count);

    std::vector<MtlMaterial> again(count);
    MaterialReport again_report{};
    const MtlResult second = parse_mtl(text, kLibrary, again, again_report);
    check(second.status == result.status && second.line == result.line && second.count == result.count);
    check(same_report(again_report, report));
    for (std::size_t k = 0; k < result.count; ++k) check(same_material(again[k], out[k]));

    if (count > 0) {
        std::vector<MtlMaterial> fewer(count - 1);
        MaterialReport fewer_report{};
        const MtlResult short_result = parse_mtl(text, kLibrary, fewer, fewer_report);
        check_result(text, short_result, fewer, fewer_report);
        if (result.status == Status::ok) check(short_result.status == Status::too_many_materials);
        check(short_result.status == Status::too_many_materials ||
              (short_result.status == result.status && short_result.line == result.line));
        for (std::size_t k = 0; k < short_result.count; ++k) check(same_material(fewer[k], out[k]));
    }
    check_prepare(text, result, out);
    if (result.status != Status::ok) {
        const std::string_view line = host::text_line(text, result.line);
        check(line.empty() || within(line, text));
        const std::string message = host::mtl_problem(result.status, text, result.line);
        check(!message.empty() && message.size() <= 200 && message.find_first_of("\r\n") == std::string::npos);
    }
    return 0;
}
