// fxr compare's report: the summary of one scene or of a grid as JSON (nlohmann/json), with its
// figures to 9 significant digits and null where not finite.
#include "compare_command.hpp"

#include <cmath>
#include <string>

#include "json.hpp"

namespace fxr::host {

namespace {

// A figure as JSON: 9 significant digits (the double nearest the 9-digit decimal, which the JSON
// writer prints in at most 9 digits); null where it is not finite, as JSON has no NaN or infinity.
Json figure(double v) {
    if (!std::isfinite(v)) return nullptr;
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", v);
    return std::strtod(text, nullptr);
}

Json figure(const std::optional<double>& v) { return v ? figure(*v) : Json(nullptr); }

// A Q16.16 coordinate as a JSON number: an integer when whole, else the double, which holds it exactly.
Json q16_number(std::int32_t v) {
    if ((v & (kOneQ16 - 1)) == 0) return v >> kQ16;
    return std::ldexp(static_cast<double>(v), -kQ16);
}

Json eye_array(const Vec3q16& v) { return Json::array({q16_number(v.x), q16_number(v.y), q16_number(v.z)}); }

}  // namespace

std::string summary_json(const std::string& model, const CompareOptions& options, const CompareSummary& s, int indent) {
    const RenderOptions& r = options.render;
    const Lighting& lighting = r.scene.lighting;
    const bool wire = r.scene.mode == ShadeMode::wire;
    Json j;
    j["model"] = model;
    j["reference"] = kReferenceNames[static_cast<std::size_t>(options.reference)];
    if (!s.renderer.empty()) j["renderer"] = s.renderer;
    j["mode"] = kModeNames[static_cast<std::size_t>(r.scene.mode)];
    j["cull"] = kCullNames[static_cast<std::size_t>(r.scene.cull)];
    j["winding"] = kWindingNames[static_cast<std::size_t>(r.body.winding)];
    j["size"] = std::to_string(r.width) + "x" + std::to_string(r.height);
    j["rgb"] = lighting.rgb;
    j["lights"] = lighting.light_count;
    j["range"] = lighting.range == RangePolicy::frame_max ? "frame-max" : "clamp";
    j["perspective_correct"] = r.scene.perspective_correct;
    j["eye"] = eye_array(r.scene.camera.eye);
    j["positions"] = s.positions;
    j["covered_int"] = s.covered_int;
    j["covered_float"] = s.covered_float;
    // Each figure, and with a grid the eye where it was worst, under the same name in worst_eye.
    Json eyes;
    const auto worst = [&](const std::string& name, Json value, const Vec3q16& eye) {
        j[name] = std::move(value);
        if (options.grid > 0) eyes[name] = eye_array(eye);
    };
    const CompareSummary::Eyes& e = s.worst_eye;
    worst("coverage_mismatch", s.coverage_mismatch, e.coverage_mismatch);
    worst("mismatch_ratio", figure(s.mismatch_ratio), e.mismatch_ratio);
    worst("coverage_iou", figure(s.coverage_iou), e.coverage_iou);
    worst("max_abs_err", s.max_abs_err, e.max_abs_err);
    worst("mean_abs_err", figure(s.mean_abs_err), e.mean_abs_err);
    worst("within_1", figure(s.within_1), e.within_1);
    if (!wire) worst("face_mismatch", s.face_mismatch, e.face_mismatch);
    worst("max_abs_err_same_face", s.max_abs_err_same_face, e.max_abs_err_same_face);
    worst("max_abs_err_shading", s.max_abs_err_shading, e.max_abs_err_shading);
    worst("within_1_same_face", figure(s.within_1_same_face), e.within_1_same_face);
    worst("within_1_shading", figure(s.within_1_shading), e.within_1_shading);
    worst("mean_abs_err_shading", figure(s.mean_abs_err_shading), e.mean_abs_err_shading);
    worst("coverage_mismatch_1px", s.coverage_mismatch_1px, e.coverage_mismatch_1px);
    worst("bad_pixels", s.bad_pixels, e.bad_pixels);
    worst("within_565", figure(s.within_565), e.within_565);
    worst("psnr_levels_db", figure(s.psnr_levels_db), e.psnr_levels_db);
    worst("psnr_rgb565_db", figure(s.psnr_rgb565_db), e.psnr_rgb565_db);
    worst("vertex_err_px", figure(s.vertex_err_px), e.vertex_err_px);
    j["vertex_err_mean_px"] = figure(s.vertex_err_mean_px);
    j["vertex_drawable_mismatch"] = s.vertex_drawable_mismatch;
    if (s.channels > 1) {
        Json& channels = j["channels"] = Json::array();
        for (const CompareSummary::Channel& m : s.channel) {
            channels.push_back({{"max_abs_err", m.max_abs_err},
                                {"mean_abs_err", figure(m.mean_abs_err)},
                                {"within_1", figure(m.within_1)},
                                {"max_abs_err_same_face", m.max_abs_err_same_face},
                                {"max_abs_err_shading", m.max_abs_err_shading},
                                {"within_1_shading", figure(m.within_1_shading)},
                                {"mean_abs_err_shading", figure(m.mean_abs_err_shading)}});
        }
    }
    if (s.surface) {
        j["surface"] = true;
        // The fields' figures under `name`; their worst eyes as NAME_max_step and so on.
        const auto fields = [&](const std::string& name, const CompareSummary::Fields& f) {
            j[name] = {{"pixels", f.pixels},
                       {"max_step", figure(f.max_step)},
                       {"mean_step", figure(f.mean_step)},
                       {"within_1", figure(f.within_1)}};
            if (options.grid == 0) return;
            eyes[name + "_max_step"] = eye_array(f.max_step_eye);
            eyes[name + "_mean_step"] = eye_array(f.mean_step_eye);
            eyes[name + "_within_1"] = eye_array(f.within_1_eye);
        };
        fields("fields", s.fields);
        fields("textured_fields", s.textured_fields);
        if (s.texels_measured) {
            j["texels"] = {{"pixels", s.texel_pixels},
                           {"other_ratio", figure(s.texel_other_ratio)},
                           {"far_ratio", figure(s.texel_far_ratio)}};
            if (options.grid > 0) {
                eyes["texels_other_ratio"] = eye_array(s.texel_other_eye);
                eyes["texels_far_ratio"] = eye_array(s.texel_far_eye);
            }
        }
    }
    if (options.grid > 0) j["worst_eye"] = std::move(eyes);
    return dump_json(j, indent);
}

const char* const kCompareFiguresNote =
    "max_abs_err counts every pixel both cover, edges included: a pixel whose centre one renderer\n"
    "puts in another face than the other shows two faces' levels, far apart (face_mismatch counts\n"
    "them). The shading alone is max_abs_err_shading and within_1_shading; fxr compare --help says\n"
    "what each figure is.\n";

}  // namespace fxr::host
