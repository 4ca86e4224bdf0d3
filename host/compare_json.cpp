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
    j["coverage_mismatch"] = s.coverage_mismatch;
    j["mismatch_ratio"] = figure(s.mismatch_ratio);
    j["coverage_iou"] = figure(s.coverage_iou);
    j["max_abs_err"] = s.max_abs_err;
    j["mean_abs_err"] = figure(s.mean_abs_err);
    j["within_1"] = figure(s.within_1);
    if (!wire) j["face_mismatch"] = s.face_mismatch;
    j["max_abs_err_same_face"] = s.max_abs_err_same_face;
    j["max_abs_err_shading"] = s.max_abs_err_shading;
    j["within_1_same_face"] = figure(s.within_1_same_face);
    j["within_1_shading"] = figure(s.within_1_shading);
    j["mean_abs_err_shading"] = figure(s.mean_abs_err_shading);
    j["coverage_mismatch_1px"] = s.coverage_mismatch_1px;
    j["bad_pixels"] = s.bad_pixels;
    j["within_565"] = figure(s.within_565);
    j["psnr_levels_db"] = figure(s.psnr_levels_db);
    j["psnr_rgb565_db"] = figure(s.psnr_rgb565_db);
    j["vertex_err_px"] = figure(s.vertex_err_px);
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
        const auto fields = [](const CompareSummary::Fields& f) {
            return Json{{"pixels", f.pixels},
                        {"max_step", figure(f.max_step)},
                        {"mean_step", figure(f.mean_step)},
                        {"within_1", figure(f.within_1)}};
        };
        j["fields"] = fields(s.fields);
        j["textured_fields"] = fields(s.textured_fields);
        if (s.texels_measured) {
            j["texels"] = {{"pixels", s.texel_pixels},
                           {"other_ratio", figure(s.texel_other_ratio)},
                           {"far_ratio", figure(s.texel_far_ratio)}};
        }
    }
    if (options.grid > 0) {
        const CompareSummary::Eyes& e = s.worst_eye;
        Json& eyes = j["worst_eye"];
        eyes["coverage_mismatch"] = eye_array(e.coverage_mismatch);
        eyes["mismatch_ratio"] = eye_array(e.mismatch_ratio);
        eyes["coverage_iou"] = eye_array(e.coverage_iou);
        eyes["max_abs_err"] = eye_array(e.max_abs_err);
        eyes["mean_abs_err"] = eye_array(e.mean_abs_err);
        eyes["within_1"] = eye_array(e.within_1);
        if (!wire) eyes["face_mismatch"] = eye_array(e.face_mismatch);
        eyes["max_abs_err_same_face"] = eye_array(e.max_abs_err_same_face);
        eyes["max_abs_err_shading"] = eye_array(e.max_abs_err_shading);
        eyes["within_1_same_face"] = eye_array(e.within_1_same_face);
        eyes["within_1_shading"] = eye_array(e.within_1_shading);
        eyes["mean_abs_err_shading"] = eye_array(e.mean_abs_err_shading);
        eyes["coverage_mismatch_1px"] = eye_array(e.coverage_mismatch_1px);
        eyes["bad_pixels"] = eye_array(e.bad_pixels);
        eyes["within_565"] = eye_array(e.within_565);
        eyes["psnr_levels_db"] = eye_array(e.psnr_levels_db);
        eyes["psnr_rgb565_db"] = eye_array(e.psnr_rgb565_db);
        eyes["vertex_err_px"] = eye_array(e.vertex_err_px);
        if (s.surface) {
            eyes["fields_max_step"] = eye_array(s.fields.max_step_eye);
            eyes["fields_mean_step"] = eye_array(s.fields.mean_step_eye);
            eyes["fields_within_1"] = eye_array(s.fields.within_1_eye);
            eyes["textured_fields_max_step"] = eye_array(s.textured_fields.max_step_eye);
            eyes["textured_fields_mean_step"] = eye_array(s.textured_fields.mean_step_eye);
            eyes["textured_fields_within_1"] = eye_array(s.textured_fields.within_1_eye);
            if (s.texels_measured) {
                eyes["texels_other_ratio"] = eye_array(s.texel_other_eye);
                eyes["texels_far_ratio"] = eye_array(s.texel_far_eye);
            }
        }
    }
    return dump_json(j, indent);
}

const char* const kCompareFiguresNote =
    "max_abs_err counts every pixel both cover, edges included: a pixel whose centre one renderer\n"
    "puts in another face than the other shows two faces' levels, far apart (face_mismatch counts\n"
    "them). The shading alone is max_abs_err_shading and within_1_shading; fxr compare --help says\n"
    "what each figure is.\n";

}  // namespace fxr::host
