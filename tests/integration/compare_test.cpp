// `fxr compare` (host/compare_command.*): the metric functions on hand-made buffers whose figures
// are known, the JSON line, option errors, and the integer core against the float reference on the
// shipped bodies within the bounds the core promises.
#include <gtest/gtest.h>

#include "measure/measure_targets.hpp"

#include <cmath>
#include <iostream>
#include <limits>
#include <utility>
#include <sstream>
#include <string>
#include <vector>

#include <algorithm>

#include "compare_command.hpp"
#include "json.hpp"
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>
#include "reference_bodies.hpp"
#include "test_bodies.hpp"

namespace fxr::host {
namespace {

// ---- the metrics on hand-made 3x2 buffers ----

// Core:      10 20 22 | -- 50 60      (-- not covered)   faces 1 1 2 | - 3 4
// Reference: 10 21 33 | 7  -- 60                         faces 1 1 5 | 6 - 4
// Both cover 0, 1, 2, 5 with errors 0, 1, 11, 0; pixel 3 only the reference, pixel 4 only the core.
// Pixel 2 shows face 2 in the core and face 5 in the reference: a face mismatch, so the same-face
// figures are over pixels 0, 1, 5 (errors 0, 1, 0). Both coverage mismatches have covered pixels of
// the other renderer next to them.
const std::vector<std::uint8_t> kIntLevels{10, 20, 22, 0, 50, 60};
const std::vector<std::uint8_t> kIntCovered{1, 1, 1, 0, 1, 1};
const std::vector<std::uint32_t> kIntFaces{1, 1, 2, kNoFace, 3, 4};
const std::vector<std::uint8_t> kFloatLevels{10, 21, 33, 7, 0, 60};
const std::vector<std::uint8_t> kFloatCovered{1, 1, 1, 1, 0, 1};
const std::vector<std::uint32_t> kFloatFaces{1, 1, 5, 6, kNoFace, 4};
const LevelView kInt{kIntLevels, kIntCovered, kIntFaces};
const LevelView kFloat{kFloatLevels, kFloatCovered, kFloatFaces};

TEST(CompareMetrics, HandMadeLevels) {
    const LevelMetrics m = compare_levels(3, 2, kInt, kFloat);
    EXPECT_EQ(m.covered_int, 5u);
    EXPECT_EQ(m.covered_float, 5u);
    EXPECT_EQ(m.coverage_mismatch, 2u);
    EXPECT_EQ(m.coverage_mismatch_1px, 0u);
    EXPECT_EQ(m.both_covered, 4u);
    EXPECT_DOUBLE_EQ(m.coverage_iou, 4.0 / 6);  // both cover 4 of the 6 pixels either covers
    EXPECT_EQ(m.max_abs_err, 11);
    EXPECT_DOUBLE_EQ(m.mean_abs_err, 3.0);
    EXPECT_DOUBLE_EQ(m.within_1, 0.75);
    EXPECT_EQ(m.bad_pixels, 3u);  // two mismatches and the pixel eleven levels off
    EXPECT_EQ(m.face_mismatch, 1u);
    EXPECT_EQ(m.max_abs_err_same_face, 1);
    EXPECT_DOUBLE_EQ(m.within_1_same_face, 1.0);
}

TEST(CompareMetrics, SameFaceErrorsCountAsShading) {
    // The same faces everywhere: pixel 2's eleven levels are a shading error now.
    const LevelView same_faces{kFloatLevels, kFloatCovered, kIntFaces};
    const LevelMetrics m = compare_levels(3, 2, kInt, same_faces);
    EXPECT_EQ(m.face_mismatch, 0u);
    EXPECT_EQ(m.max_abs_err_same_face, 11);
    EXPECT_DOUBLE_EQ(m.within_1_same_face, 0.75);
}

TEST(CompareMetrics, ThinFacesAreLeftOutOfTheShadingFigures) {
    // As above, the same faces everywhere, but face 2 (pixel 2, eleven levels off) is a sliver.
    const LevelView same_faces{kFloatLevels, kFloatCovered, kIntFaces};
    const std::vector<std::uint8_t> thin{0, 0, 1, 0, 0};
    const LevelMetrics m = compare_levels(3, 2, kInt, same_faces, {thin, {}});
    EXPECT_EQ(m.max_abs_err_same_face, 11);
    EXPECT_EQ(m.max_abs_err_shading, 1);
    EXPECT_DOUBLE_EQ(m.within_1_shading, 1.0);
    EXPECT_DOUBLE_EQ(m.within_1_same_face, 0.75);
}

TEST(CompareMetrics, CoverageMismatchFarFromTheOtherRenderer) {
    // 4x3: the core covers pixel (0,0), the reference pixels (3,2) and (2,2): no neighbours of
    // each other except (2,2)-(3,2), which are the reference's own.
    const std::vector<std::uint8_t> levels(12, 9);
    std::vector<std::uint8_t> core_covered(12, 0), ref_covered(12, 0);
    core_covered[0] = 1;
    ref_covered[11] = 1;
    ref_covered[10] = 1;
    const std::vector<std::uint32_t> faces(12, 0);
    const LevelMetrics m = compare_levels(4, 3, {levels, core_covered, faces}, {levels, ref_covered, faces});
    EXPECT_EQ(m.coverage_mismatch, 3u);
    EXPECT_EQ(m.coverage_mismatch_1px, 3u);
    // Move the core's pixel next to the reference's: (1,1) touches (2,2).
    core_covered[0] = 0;
    core_covered[5] = 1;
    const LevelMetrics near = compare_levels(4, 3, {levels, core_covered, faces}, {levels, ref_covered, faces});
    EXPECT_EQ(near.coverage_mismatch, 3u);
    EXPECT_EQ(near.coverage_mismatch_1px, 1u);  // (3,2) has no core pixel within one
}

TEST(CompareMetrics, AFrameAgainstItselfHasNoError) {
    const LevelMetrics m = compare_levels(3, 2, kInt, kInt);
    EXPECT_EQ(m.covered_int, 5u);
    EXPECT_EQ(m.coverage_iou, 1.0);
    EXPECT_EQ(m.covered_float, 5u);
    EXPECT_EQ(m.coverage_mismatch, 0u);
    EXPECT_EQ(m.both_covered, 5u);
    EXPECT_EQ(m.max_abs_err, 0);
    EXPECT_EQ(m.mean_abs_err, 0.0);
    EXPECT_EQ(m.within_1, 1.0);
    EXPECT_EQ(m.bad_pixels, 0u);
    EXPECT_EQ(m.face_mismatch, 0u);
    EXPECT_EQ(m.max_abs_err_same_face, 0);
}

TEST(CompareMetrics, LevelsOfUncoveredPixelsAreIgnored) {
    std::vector<std::uint8_t> other = kIntLevels;
    other[3] = 200;  // not covered by either
    const LevelMetrics m = compare_levels(3, 2, kInt, {other, kIntCovered, kIntFaces});
    EXPECT_EQ(m.max_abs_err, 0);
}

TEST(CompareMetrics, HandMadeImages) {
    // Pixel 0 equal; pixel 1 blue one step apart (within); pixel 2 green two steps apart (not).
    const std::vector<std::uint16_t> core{0x0000, 0x0001, 0x0040};
    const std::vector<std::uint16_t> ref565{0x0000, 0x0000, 0x0000};
    // rgb888: pixel 0 off by 3 in red; pixels 1 and 2 against the core's expansions 0,0,8 and 0,8,0.
    const std::vector<std::uint8_t> ref888{3, 0, 0, 0, 0, 8, 0, 8, 0};
    const ImageMetrics m = compare_images(core, ref565, ref888);
    EXPECT_DOUBLE_EQ(m.within_565, 2.0 / 3);
    ASSERT_TRUE(m.psnr_rgb565_db.has_value());
    EXPECT_NEAR(*m.psnr_rgb565_db, 10 * std::log10(255.0 * 255.0 / (9.0 / 9)), 1e-9);  // squared errors 9, 0, 0 over 9

    const std::vector<std::uint8_t> off{0, 0, 0, 0, 0, 9, 0, 8, 0};  // only pixel 1's blue off, by 1
    const ImageMetrics n = compare_images(core, ref565, off);
    EXPECT_NEAR(*n.psnr_rgb565_db, 10 * std::log10(255.0 * 255.0 * 9), 1e-9);
}

TEST(CompareMetrics, IdenticalImagesHaveNoPsnr) {
    const std::vector<std::uint16_t> core{0x0000, 0xFFFF};
    const std::vector<std::uint8_t> rgb{0, 0, 0, 255, 255, 255};
    const ImageMetrics m = compare_images(core, core, rgb);
    EXPECT_EQ(m.within_565, 1.0);
    EXPECT_FALSE(m.psnr_rgb565_db.has_value());
}

// The levels' PSNR: the core's levels against the reference's unrounded values, over the pixels
// both cover (kInt's coverage against the reference's NaN), values beyond 255 clamped.
TEST(CompareMetrics, LevelsPsnrIsAgainstTheUnroundedValues) {
    ReferenceFrame frame;
    const float nan = std::numeric_limits<float>::quiet_NaN();
    // Errors over pixels 0, 1, 2, 5 (3 and 4 are covered by one only): 0.5, 0.5, 0 and 60 - 255
    // (300 clamped to the largest level).
    frame.intensity = {9.5f, 20.5f, 22.0f, 7.0f, nan, 300.0f};
    const auto psnr = levels_psnr_db(kInt, frame);
    ASSERT_TRUE(psnr.has_value());
    EXPECT_NEAR(*psnr, 10 * std::log10(255.0 * 255.0 / ((0.25 + 0.25 + 195.0 * 195.0) / 4)), 1e-9);
    frame.intensity = {10.0f, 20.0f, 22.0f, 7.0f, nan, 60.0f};
    EXPECT_FALSE(levels_psnr_db(kInt, frame).has_value()) << "no error: no PSNR";
    frame.intensity = {nan, nan, nan, nan, nan, nan};
    EXPECT_FALSE(levels_psnr_db(kInt, frame).has_value()) << "no pixel both cover";
    // Three channels: every channel of every pixel both cover.
    const std::vector<std::uint8_t> rgb_levels{10, 20, 30, 0, 0, 0};
    const std::vector<std::uint8_t> rgb_covered{1, 0};
    const std::vector<std::uint32_t> rgb_faces{1, kNoFace};
    frame.rgb = true;
    frame.intensity = {10.0f, nan};
    frame.channels = {10.0f, 21.0f, 32.0f, nan, nan, nan};
    const auto rgb = levels_psnr_db({rgb_levels, rgb_covered, rgb_faces, 3}, frame);
    ASSERT_TRUE(rgb.has_value());
    EXPECT_NEAR(*rgb, 10 * std::log10(255.0 * 255.0 / (5.0 / 3)), 1e-9);  // squared errors 0, 1, 4
}

TEST(CompareMetrics, HeatMap) {
    const std::vector<std::uint8_t> rgb = diff_image(kIntLevels, kIntCovered, kFloatLevels, kFloatCovered);
    ASSERT_EQ(rgb.size(), 18u);
    const auto pixel = [&](std::size_t i) { return std::vector<int>{rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]}; };
    EXPECT_EQ(pixel(0), (std::vector<int>{0, 0, 0}));        // equal
    EXPECT_EQ(pixel(1), (std::vector<int>{64, 64, 64}));     // one level
    EXPECT_EQ(pixel(2), (std::vector<int>{255, 255, 255}));  // eleven levels: saturated
    EXPECT_EQ(pixel(3), (std::vector<int>{255, 0, 255}));    // only the reference
    EXPECT_EQ(pixel(4), (std::vector<int>{255, 0, 255}));    // only the core
    EXPECT_EQ(pixel(5), (std::vector<int>{0, 0, 0}));
}

// RGB, 2x1: core (10, 20, 30) (100, 100, 100), reference (10, 22, 30) (101, 100, 96), both
// covered, the same face. A pixel's error is its worst channel's: 2 and 4.
const std::vector<std::uint8_t> kIntRgb{10, 20, 30, 100, 100, 100};
const std::vector<std::uint8_t> kFloatRgb{10, 22, 30, 101, 100, 96};
const std::vector<std::uint8_t> kBothCovered{1, 1};
const std::vector<std::uint32_t> kOneFace{7, 7};

TEST(CompareMetrics, RgbPixelsTakeTheirWorstChannel) {
    const LevelView core{kIntRgb, kBothCovered, kOneFace, 3}, reference{kFloatRgb, kBothCovered, kOneFace, 3};
    const LevelMetrics m = compare_levels(2, 1, core, reference);
    EXPECT_EQ(m.both_covered, 2u);
    EXPECT_EQ(m.max_abs_err, 4);
    EXPECT_DOUBLE_EQ(m.mean_abs_err, 3.0);
    EXPECT_DOUBLE_EQ(m.within_1, 0.0);
    EXPECT_EQ(m.bad_pixels, 2u);
    EXPECT_DOUBLE_EQ(m.mean_abs_err_shading, 3.0);
    // Each channel alone: errors (0, 1), (2, 0), (0, 4).
    const LevelMetrics red = compare_levels(2, 1, core, reference, {}, 0);
    const LevelMetrics green = compare_levels(2, 1, core, reference, {}, 1);
    const LevelMetrics blue = compare_levels(2, 1, core, reference, {}, 2);
    EXPECT_EQ(red.max_abs_err, 1);
    EXPECT_DOUBLE_EQ(red.within_1, 1.0);
    EXPECT_DOUBLE_EQ(red.mean_abs_err, 0.5);
    EXPECT_EQ(green.max_abs_err_shading, 2);
    EXPECT_DOUBLE_EQ(green.within_1_shading, 0.5);
    EXPECT_EQ(blue.max_abs_err_same_face, 4);
    EXPECT_DOUBLE_EQ(blue.mean_abs_err_shading, 2.0);
    // No figures for a channel that is not there, or views of different channels.
    EXPECT_EQ(compare_levels(2, 1, core, reference, {}, 3).both_covered, 0u);
    EXPECT_EQ(compare_levels(2, 1, core, {kFloatRgb, kBothCovered, kOneFace, 1}).both_covered, 0u);
}

TEST(CompareMetrics, TerminatorPixelsAreLeftOutOfTheShadingFigures) {
    // As SameFaceErrorsCountAsShading, pixel 2 (eleven levels off) lit at a terminator.
    const LevelView same_faces{kFloatLevels, kFloatCovered, kIntFaces};
    const std::vector<std::uint8_t> terminator{0, 0, 1, 0, 0, 0};
    const LevelMetrics all = compare_levels(3, 2, kInt, same_faces);
    EXPECT_DOUBLE_EQ(all.mean_abs_err_shading, 3.0);  // errors 0, 1, 11, 0
    const LevelMetrics m = compare_levels(3, 2, kInt, same_faces, {{}, terminator});
    EXPECT_EQ(m.max_abs_err_same_face, 11);
    EXPECT_EQ(m.max_abs_err_shading, 1);
    EXPECT_DOUBLE_EQ(m.within_1_shading, 1.0);
    EXPECT_DOUBLE_EQ(m.mean_abs_err_shading, 1.0 / 3);
    // The mask from the reference's margins: below kTerminatorMargin only.
    ReferenceFrame frame;
    frame.terminator = {std::numeric_limits<float>::infinity(), 1e-4f, 0.01f, static_cast<float>(kTerminatorMargin)};
    EXPECT_EQ(terminator_pixels(frame), (std::vector<std::uint8_t>{0, 1, 0, 0}));
}

TEST(CompareMetrics, RgbHeatMapShowsTheWorstChannel) {
    const std::vector<std::uint8_t> rgb = diff_image(kIntRgb, kBothCovered, kFloatRgb, kBothCovered, 3);
    EXPECT_EQ(rgb, (std::vector<std::uint8_t>{128, 128, 128, 255, 255, 255}));
}

TEST(CompareMetrics, Q16Decimals) {
    EXPECT_EQ(q16_decimal(0), "0");
    EXPECT_EQ(q16_decimal(3 * kOneQ16), "3");
    EXPECT_EQ(q16_decimal(-kOneQ16 / 2 - kOneQ16), "-1.5");
    EXPECT_EQ(q16_decimal(1), "0.0000152587890625");
    EXPECT_EQ(q16_decimal(-1), "-0.0000152587890625");
    EXPECT_EQ(q16_decimal(kMaxSceneQ16), "1024");
}

// fxr info's Ka, Kd, Ks: the shortest decimal that reads back, for every coefficient (five
// fraction digits always do: 10^-5 is below half a step of 2^-15).
TEST(CompareMetrics, Q15DecimalsAreTheShortestThatReadBack) {
    EXPECT_EQ(q15_decimal(Q15{0}), "0");
    EXPECT_EQ(q15_decimal(Q15{kOneQ15}), "1");
    EXPECT_EQ(q15_decimal(Q15{kOneQ15 / 2}), "0.5");
    EXPECT_EQ(q15_decimal(*parse_q15("0.9")), "0.9");
    EXPECT_EQ(q15_decimal(*parse_q15("0.15")), "0.15");
    EXPECT_EQ(q15_decimal(Q15{1}), "0.00003");
    for (std::int32_t raw = 0; raw <= kOneQ15; ++raw) {
        const std::string text = q15_decimal(Q15{raw});
        ASSERT_EQ(parse_q15(text), Q15{raw}) << text;
        ASSERT_LE(text.size(), 7u) << text;
        if (text.size() > 2) {
            ASSERT_NE(parse_q15(text.substr(0, text.size() - 1)), Q15{raw}) << text;  // one digit fewer
        }
    }
}

// ---- the grid ----

TEST(CompareGrid, EyesOrbitAtTheSameDistance) {
    const Camera camera = Scene{}.camera;
    const std::vector<Vec3q16> eyes = grid_eyes(camera, 16);
    ASSERT_EQ(eyes.size(), 16u);
    const double distance = std::sqrt(15.25);  // |(2,1.5,3)|
    double highest = -10, lowest = 10;
    for (std::size_t k = 0; k < eyes.size(); ++k) {
        const double x = eyes[k].x / 65536.0, y = eyes[k].y / 65536.0, z = eyes[k].z / 65536.0;
        EXPECT_NEAR(std::sqrt(x * x + y * y + z * z), distance, 1e-4) << k;
        for (std::size_t j = 0; j < k; ++j) EXPECT_FALSE(eyes[j] == eyes[k]) << j << " " << k;
        highest = std::max(highest, y);
        lowest = std::min(lowest, y);
    }
    // Elevation sines 0.9 (1 - 1/16) down to -0.9 (1 - 1/16).
    EXPECT_NEAR(highest, distance * 0.84375, 1e-4);
    EXPECT_NEAR(lowest, -distance * 0.84375, 1e-4);
    // The first azimuth is the eye's own: x and z in the proportion 2 : 3.
    EXPECT_NEAR(eyes[0].z / static_cast<double>(eyes[0].x), 1.5, 1e-3);
    EXPECT_EQ(grid_eyes(camera, 16), eyes);  // deterministic
}

// ---- options and the JSON line ----

std::vector<std::string_view> views(const std::vector<std::string>& args) {
    return std::vector<std::string_view>(args.begin(), args.end());
}

TEST(CompareOptions, ParsesSceneAndCompareOptions) {
    CompareOptions options;
    const std::vector<std::string> args{"--mode", "flat", "--grid", "4", "--eye", "-1,2,3", "--diff", "d.png", "m.obj"};
    const auto argv = views(args);
    ASSERT_TRUE(parse_compare_options(argv, options));
    EXPECT_EQ(options.render.scene.mode, ShadeMode::flat);
    EXPECT_EQ(options.grid, 4);
    EXPECT_EQ(options.render.scene.camera.eye, (Vec3q16{-kOneQ16, 2 * kOneQ16, 3 * kOneQ16}));
    EXPECT_EQ(options.diff, "d.png");
    EXPECT_EQ(options.render.model_path, "m.obj");
}

TEST(CompareOptions, RefusesBadValuesAndFrameOutput) {
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{{"--grid", "0"},
                                                                                      {"--grid", "x"},
                                                                                      {"--grid", "5000"},
                                                                                      {"--grid"},
                                                                                      {"--diff", "d.bmp"},
                                                                                      {"--diff"},
                                                                                      {"-o", "x.ppm"},
                                                                                      {"--png"},
                                                                                      {"--mode", "shiny"},
                                                                                      {"--bogus", "1"}}) {
        CompareOptions options;
        const auto argv = views(args);
        EXPECT_FALSE(parse_compare_options(argv, options)) << args[0];
    }
}

TEST(CompareOptions, SceneFlagsTakeNoValue) {
    CompareOptions options;
    const std::vector<std::string> args{"--rgb", "--grid", "4", "--perspective", "--mode", "phong", "--panels"};
    const auto argv = views(args);
    ASSERT_TRUE(parse_compare_options(argv, options));
    EXPECT_TRUE(options.render.scene.lighting.rgb);
    EXPECT_TRUE(options.render.scene.perspective_correct);
    EXPECT_EQ(options.render.scene.mode, ShadeMode::phong);
    EXPECT_EQ(options.grid, 4);
    EXPECT_TRUE(options.panels);
}

TEST(CompareOptions, JsonNamesTheLightingAndEachChannel) {
    CompareOptions options;
    options.render.scene.lighting.rgb = true;
    options.render.scene.lighting.light_count = 4;
    options.render.scene.lighting.range = RangePolicy::frame_max;
    options.render.scene.perspective_correct = true;
    options.render.scene.mode = ShadeMode::phong;
    CompareSummary summary;
    summary.channels = 3;
    summary.channel[2].max_abs_err_shading = 7;
    const std::string json = summary_json("m.obj", options, summary);
    for (const char* part : {"\"mode\":\"phong\"", "\"rgb\":true", "\"lights\":4", "\"range\":\"frame-max\"",
                             "\"perspective_correct\":true", "\"mean_abs_err_shading\":0", "\"channels\":[{"}) {
        EXPECT_NE(json.find(part), std::string::npos) << part;
    }
    EXPECT_NE(json.find("\"max_abs_err_shading\":7,"), std::string::npos);  // the blue channel's
    summary.channels = 1;
    options.render.scene.lighting.rgb = false;
    EXPECT_EQ(summary_json("m.obj", options, summary).find("\"channels\""), std::string::npos);
}

// Splits the one JSON line and checks for every key.
void expect_json_line(const std::string& text, bool grid) {
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.find('\n'), text.size() - 1) << "exactly one line";
    EXPECT_EQ(text.front(), '{');
    EXPECT_EQ(text[text.size() - 2], '}');
    for (const char* key : {"model",
                            "reference",
                            "mode",
                            "cull",
                            "size",
                            "eye",
                            "positions",
                            "covered_int",
                            "covered_float",
                            "coverage_mismatch",
                            "mismatch_ratio",
                            "coverage_iou",
                            "max_abs_err",
                            "mean_abs_err",
                            "within_1",
                            "bad_pixels",
                            "within_565",
                            "psnr_levels_db",
                            "psnr_rgb565_db",
                            "vertex_err_px",
                            "vertex_err_mean_px",
                            "vertex_drawable_mismatch"}) {
        std::string quoted = "\"";
        quoted.append(key).append("\":");
        EXPECT_NE(text.find(quoted), std::string::npos) << key;
    }
    EXPECT_EQ(text.find("\"worst_eye\":{") != std::string::npos, grid);
    EXPECT_EQ(text.find("nan"), std::string::npos);
    EXPECT_EQ(text.find("inf"), std::string::npos);
}

TEST(CompareCommand, PrintsOneJsonLine) {
    std::ostringstream out, err;
    const std::vector<std::string> args{"--size", "64x48", "--mode", "flat"};
    const auto argv = views(args);
    ASSERT_EQ(run_compare(argv, out, err), 0) << err.str();
    EXPECT_EQ(err.str(), "");
    ASSERT_NO_FATAL_FAILURE(expect_json_line(out.str(), false));
    EXPECT_NE(out.str().find("\"model\":\"<built-in cow>\""), std::string::npos);
    EXPECT_NE(out.str().find("\"mode\":\"flat\""), std::string::npos);
    EXPECT_NE(out.str().find("\"size\":\"64x48\""), std::string::npos);
    EXPECT_NE(out.str().find("\"positions\":1,"), std::string::npos);
}

TEST(CompareCommand, GridPrintsOneJsonLineWithWorstEyes) {
    std::ostringstream out, err;
    const std::vector<std::string> args{"--size", "48x48", "--grid", "3", "--mode", "wire"};
    const auto argv = views(args);
    ASSERT_EQ(run_compare(argv, out, err), 0) << err.str();
    ASSERT_NO_FATAL_FAILURE(expect_json_line(out.str(), true));
    EXPECT_NE(out.str().find("\"positions\":3,"), std::string::npos);
    EXPECT_NE(out.str().find("\"mode\":\"wire\""), std::string::npos);
    const Json json = Json::parse(out.str());
    EXPECT_FALSE(json.contains("face_mismatch")) << "wire lines are no faces' pixels";
    EXPECT_FALSE(json["worst_eye"].contains("face_mismatch"));
    EXPECT_EQ(json["worst_eye"].size(), 17u);
    for (const auto& [figure, eye] : json["worst_eye"].items()) {
        ASSERT_TRUE(eye.is_array()) << figure;
        ASSERT_EQ(eye.size(), 3u) << figure;
        for (const Json& coordinate : eye) EXPECT_TRUE(coordinate.is_number()) << figure;
    }
    EXPECT_EQ(json["eye"], Json::parse("[2,1.5,3]"));
}

// Gouraud: the levels' PSNR measures the shading alone and is far above the RGB565 image's, whose
// rounding of every channel to 5 or 6 bits dominates it; filled modes report face_mismatch.
TEST(CompareCommand, LevelsPsnrAboveTheRgb565ImagesOnGouraud) {
    std::ostringstream out, err;
    const std::vector<std::string> args{"--size", "64x64", "--mode", "gouraud", "--grid", "2"};
    const auto argv = views(args);
    ASSERT_EQ(run_compare(argv, out, err), 0) << err.str();
    const Json json = Json::parse(out.str());
    ASSERT_TRUE(json["psnr_levels_db"].is_number()) << out.str();
    ASSERT_TRUE(json["psnr_rgb565_db"].is_number()) << out.str();
    EXPECT_GT(json["psnr_levels_db"].get<double>(), json["psnr_rgb565_db"].get<double>() + 3);
    EXPECT_TRUE(json["face_mismatch"].is_number_unsigned());
    EXPECT_TRUE(json["worst_eye"]["face_mismatch"].is_array());
}

TEST(CompareCommand, UsageAndModelErrors) {
    {
        std::ostringstream out, err;
        const std::vector<std::string> args{"--grid", "0"};
        const auto argv = views(args);
        EXPECT_EQ(run_compare(argv, out, err), 2);
        EXPECT_EQ(out.str(), "");
        EXPECT_EQ(err.str(),
                  "fxr compare: bad value for --grid: '0' (a count, 1..1024)\n"
                  "Try 'fxr compare --help' for more information.\n");
    }
    {
        std::ostringstream out, err;
        const std::vector<std::string> args{test::model_path("no-such.obj")};
        const auto argv = views(args);
        EXPECT_EQ(run_compare(argv, out, err), 1);
        EXPECT_EQ(out.str(), "");
        EXPECT_NE(err.str().find("no-such.obj"), std::string::npos);
    }
    {
        std::ostringstream out, err;
        const std::vector<std::string> args{"--eye", "0,0,0"};
        const auto argv = views(args);
        EXPECT_EQ(run_compare(argv, out, err), 1);
        EXPECT_NE(err.str().find("cannot render"), std::string::npos);
    }
}

// ---- the core against the reference on shipped bodies ----

// The bounds the core promises against the reference in filled modes: coverage and the shading of
// pixels that show the same face; pixels that show another face (an edge on the other side of a
// pixel centre) are bounded by count. The all-pixel figures are bounded as the accuracy issue
// states on the scenes where they hold (the default ones), and only reported on the grids.
void expect_within_bounds(const CompareSummary& s, const std::string& what, bool all_pixel_bounds = true) {
    std::cout << what << ": covered " << s.covered_int << ", mismatch " << s.coverage_mismatch << " (ratio "
              << s.mismatch_ratio << "), faces " << s.face_mismatch << ", max " << s.max_abs_err << " (same face "
              << s.max_abs_err_same_face << "), within_1 " << s.within_1 << " (same face " << s.within_1_same_face
              << "), within_565 " << s.within_565 << ", psnr levels " << s.psnr_levels_db.value_or(-1) << " dB, RGB565 "
              << s.psnr_rgb565_db.value_or(-1) << " dB, vertex " << s.vertex_err_px << " px\n";
    EXPECT_GT(s.covered_int, 1000u) << what;
    EXPECT_LE(s.mismatch_ratio, 0.001) << what;
    EXPECT_LE(static_cast<double>(s.face_mismatch), 0.005 * static_cast<double>(s.covered_int)) << what;
    EXPECT_GE(s.within_1_same_face, 0.999) << what;
    EXPECT_LE(s.max_abs_err_same_face, 3) << what;
    if (all_pixel_bounds) {
        EXPECT_GE(s.within_1, 0.999) << what;
        EXPECT_LE(s.mean_abs_err, 0.05) << what;
    }
    EXPECT_GE(s.within_565, 0.999) << what;
    EXPECT_LE(s.vertex_err_px, 1.0 / 64) << what;
    EXPECT_EQ(s.vertex_drawable_mismatch, 0u) << what;
}

class CompareModels : public testing::TestWithParam<std::tuple<const char*, ShadeMode>> {};

TEST_P(CompareModels, DefaultSceneWithinBounds) {
    const auto [name, mode] = GetParam();
    LoadedBody core;
    ReferenceBody reference;
    ASSERT_NO_FATAL_FAILURE(test::load_both(name, core, reference));
    CompareOptions options;
    options.render.scene.mode = mode;
    CompareSummary summary;
    std::vector<std::uint8_t> heat;
    ASSERT_TRUE(run_comparison(core, reference, options, summary, &heat));
    EXPECT_EQ(summary.positions, 1);
    EXPECT_EQ(heat.size(), 240u * 240u * 3u);
    expect_within_bounds(summary, std::string(name) + (mode == ShadeMode::flat ? " flat" : " gouraud"));
}

INSTANTIATE_TEST_SUITE_P(Fer, CompareModels,
                         testing::Combine(testing::Values("fer/kocka.obj", "fer/teddy.obj"),
                                          testing::Values(ShadeMode::flat, ShadeMode::gouraud)),
                         [](const testing::TestParamInfo<CompareModels::ParamType>& param_info) {
                             return test::test_name_of(std::get<0>(param_info.param)) +
                                    (std::get<1>(param_info.param) == ShadeMode::flat ? "_flat" : "_gouraud");
                         });

TEST(CompareModels, BunnyGouraudGridOf16WithinBounds) {
    LoadedBody core;
    ReferenceBody reference;
    ASSERT_NO_FATAL_FAILURE(test::load_both("real/bunny.obj", core, reference));
    CompareOptions options;
    options.grid = 16;
    CompareSummary summary;
    ASSERT_TRUE(run_comparison(core, reference, options, summary));
    EXPECT_EQ(summary.positions, 16);
    expect_within_bounds(summary, "real/bunny.obj gouraud, grid 16");
}

// --ortho: the float reference projects in parallel as the core does (x' = x f, the depth linear in
// z, the screen test for the scene test, attributes linear on the screen), fitted and with a given
// half, over a grid of eyes: within the bounds of the perspective views (it was a perspective
// frame against a parallel one, 23 % of the cow's coverage apart).
TEST(CompareModels, OrthographicWithinBounds) {
    for (const char* name : {"real/cow.obj", "fer/teddy.obj"}) {
        LoadedBody core;
        ReferenceBody reference;
        ASSERT_NO_FATAL_FAILURE(test::load_both(name, core, reference));
        for (const std::int32_t half_q16 : {0, 3 * kOneQ16 / 2}) {
            for (const ShadeMode mode : {ShadeMode::flat, ShadeMode::gouraud}) {
                CompareOptions options;
                options.render.scene.camera.projection = Projection::orthographic(Q16{half_q16});
                options.render.scene.mode = mode;
                options.grid = 8;
                CompareSummary summary;
                ASSERT_TRUE(run_comparison(core, reference, options, summary));
                EXPECT_GE(summary.coverage_iou, 0.99) << name;
                EXPECT_LT(summary.vertex_err_px, 1.0 / 16) << name;
                expect_within_bounds(summary, std::string(name) + " --ortho, grid 8", false);
            }
        }
    }
}

// The metrics can fail: a frame against the reference of a different scene is far off.
TEST(CompareModels, AnotherSceneIsFarOff) {
    LoadedBody core;
    ReferenceBody reference;
    ASSERT_NO_FATAL_FAILURE(test::load_both("fer/teddy.obj", core, reference));
    RenderOptions options;
    LevelFrame levels;
    ASSERT_TRUE(render_levels(core, options, levels));
    RenderOptions moved = options;
    moved.scene.camera.eye.x += kOneQ16 / 4;
    ReferenceFrame frame;
    ASSERT_EQ(render_reference(reference, moved, frame), Status::ok);
    std::vector<std::uint8_t> ref_levels, ref_covered;
    reference_levels(frame, ref_levels, ref_covered);
    const LevelMetrics m =
        compare_levels(240, 240, {levels.levels, levels.covered, levels.faces}, {ref_levels, ref_covered, frame.face});
    EXPECT_GT(static_cast<double>(m.coverage_mismatch), 0.01 * static_cast<double>(m.covered_int));
    EXPECT_GT(m.max_abs_err, 3);
}

// Two coloured lights (the default one reddish, a blue one from the right) on teddy.
Lighting two_coloured_lights() {
    Lighting lighting = Scene{}.lighting;
    lighting.rgb = true;
    lighting.diffuse_k = same_k(Q15{kOneQ15 * 3 / 5});
    lighting.lights[0].level = {255, 160, 120};
    lighting.lights[1] = point_light({3 * kOneQ16, kOneQ16, kOneQ16}, {60, 90, 255});
    lighting.light_count = 2;
    return lighting;
}

TEST(CompareModels, RgbPhongWithinBoundsOnEveryChannel) {
    LoadedBody core;
    ReferenceBody reference;
    ASSERT_NO_FATAL_FAILURE(test::load_both("fer/teddy.obj", core, reference));
    CompareOptions options;
    options.render.scene.mode = ShadeMode::phong;
    options.render.scene.lighting = two_coloured_lights();
    CompareSummary summary;
    std::vector<std::uint8_t> heat;
    ASSERT_TRUE(run_comparison(core, reference, options, summary, &heat));
    EXPECT_EQ(summary.channels, 3);
    EXPECT_EQ(heat.size(), 240u * 240u * 3u);
    expect_within_bounds(summary, "fer/teddy.obj phong, two coloured lights");
    for (const CompareSummary::Channel& channel : summary.channel) {
        EXPECT_LE(channel.max_abs_err, summary.max_abs_err);  // the worst channel of each pixel bounds each
        EXPECT_GE(channel.within_1_shading, summary.within_1_shading);
        EXPECT_LE(channel.max_abs_err_shading, 3);
    }
}

// The per-channel figures can fail: the reference of the scene with red and blue swapped is far off
// in those channels and exact in green.
TEST(CompareModels, SwappedChannelsAreFarOff) {
    LoadedBody core;
    ReferenceBody reference;
    ASSERT_NO_FATAL_FAILURE(test::load_both("fer/teddy.obj", core, reference));
    RenderOptions options;
    options.scene.mode = ShadeMode::flat;
    options.scene.lighting = two_coloured_lights();
    LevelFrame levels;
    ASSERT_TRUE(render_levels(core, options, levels));
    ASSERT_EQ(levels.channels, 3);
    RenderOptions swapped = options;
    for (int l = 0; l < 2; ++l)
        std::swap(swapped.scene.lighting.lights[static_cast<std::size_t>(l)].level[0],
                  swapped.scene.lighting.lights[static_cast<std::size_t>(l)].level[2]);
    ReferenceFrame frame;
    ASSERT_EQ(render_reference(reference, swapped, frame), Status::ok);
    std::vector<std::uint8_t> ref_levels, ref_covered;
    reference_levels(frame, ref_levels, ref_covered);
    const LevelView core_view{levels.levels, levels.covered, levels.faces, 3},
        reference_view{ref_levels, ref_covered, frame.face, 3};
    EXPECT_GT(compare_levels(240, 240, core_view, reference_view, {}, 0).max_abs_err_same_face, 50);
    EXPECT_LE(compare_levels(240, 240, core_view, reference_view, {}, 1).max_abs_err_same_face, 1);
    EXPECT_GT(compare_levels(240, 240, core_view, reference_view, {}, 2).max_abs_err_same_face, 50);
}

// ---- a surface's figures: RGB565 fields and texels ----

// A 3x1 reference frame of faces 0, 0, 1 (face 1 untextured), its fields and texels as given.
ReferenceFrame surface_frame(const std::vector<float>& fields, const std::vector<std::int32_t>& texels) {
    ReferenceFrame frame;
    frame.width = 3;
    frame.height = 1;
    frame.surface = frame.rgb = true;
    frame.face = {0, 0, 1};
    frame.fields = fields;
    frame.texels = texels;
    frame.face_textures = {0, -1};
    return frame;
}

TEST(CompareSurface, FieldsInStepsOfEachField) {
    // Pixel 0: the reference (10.5, 20, 3.25) against the core's (10, 21, 3): 0.5, 1, 0.25 steps.
    // Pixel 1: (0, 62.5, 31) against (2, 63, 31): 2 steps of red. Pixel 2 (untextured): exact.
    const ReferenceFrame frame = surface_frame({10.5f, 20, 3.25f, 0, 62.5f, 31, 4, 8, 12}, {5, 6, 7, 6, -1, -1});
    const std::vector<std::uint16_t> core{(10 << 11) | (21 << 5) | 3, (2 << 11) | (63 << 5) | 31,
                                          (4 << 11) | (8 << 5) | 12};
    const std::vector<std::uint32_t> faces{0, 0, 1};
    const FieldMetrics all = compare_fields(core, faces, frame, {}, FieldPixels::all);
    EXPECT_EQ(all.pixels, 3u);
    EXPECT_DOUBLE_EQ(all.max_step, 2);
    EXPECT_DOUBLE_EQ(all.mean_step, (0.5 + 1 + 0.25 + 2 + 0.5) / 9);
    EXPECT_DOUBLE_EQ(all.within_1, 2.0 / 3);
    const FieldMetrics textured = compare_fields(core, faces, frame, {}, FieldPixels::textured);
    EXPECT_EQ(textured.pixels, 2u);
    EXPECT_DOUBLE_EQ(textured.within_1, 0.5);
    // Where the core's sample point falls in another texel (pixel 1), the textured figures leave it out.
    const std::vector<std::int32_t> core_texels{5, 6, 8, 6, -1, -1};
    const FieldMetrics same_texel = compare_fields(core, faces, frame, {}, FieldPixels::textured, core_texels);
    EXPECT_EQ(same_texel.pixels, 1u);
    EXPECT_DOUBLE_EQ(same_texel.max_step, 1);
    // Another face in the core, a thin face, a pixel at a terminator: left out.
    const std::vector<std::uint32_t> other_faces{1, 0, 1};
    EXPECT_EQ(compare_fields(core, other_faces, frame, {}, FieldPixels::all).pixels, 2u);
    const std::vector<std::uint8_t> thin{1, 0}, terminator{0, 0, 1};
    EXPECT_EQ(compare_fields(core, faces, frame, {thin, {}}, FieldPixels::all).pixels, 1u);
    EXPECT_EQ(compare_fields(core, faces, frame, {{}, terminator}, FieldPixels::all).pixels, 2u);
}

TEST(CompareSurface, TexelStepsGoRoundTheEdgeUnderRepeat) {
    ReferenceBody body;
    body.textures = {ReferenceTexture{std::vector<std::uint16_t>(8 * 4), 8, 4, Sampling::nearest, Wrap::repeat}};
    // Pixel 0: texel 7 against 0 (one step round the edge); pixel 1: 2 against 5 (three steps).
    const ReferenceFrame frame = surface_frame(std::vector<float>(9, 0), {0, 1, 5, 3, -1, -1});
    const std::vector<std::uint32_t> faces{0, 0, 1};
    const std::vector<std::int32_t> core{7, 1, 2, 3, -1, -1};
    TexelMetrics m = compare_texels(core, faces, frame, body, {});
    EXPECT_EQ(m.pixels, 2u);
    EXPECT_EQ(m.other, 2u);
    EXPECT_EQ(m.far, 1u);
    body.textures[0].wrap = Wrap::clamp;  // no way round: 7 steps
    m = compare_texels(core, faces, frame, body, {});
    EXPECT_EQ(m.far, 2u);
    const std::vector<std::int32_t> same{0, 1, 5, 3, -1, -1};
    m = compare_texels(same, faces, frame, body, {});
    EXPECT_EQ(m.other, 0u);
    const std::vector<std::uint8_t> thin{1, 0};
    EXPECT_EQ(compare_texels(core, faces, frame, body, thin).pixels, 0u);
}

// The texels core_texels finds are those the core samples: the body rendered with its own textures
// in the same scene (white, the ambient term of level 255 alone) shows at each textured pixel the
// texel core_texels names. Under Phong too, where the texel coordinates follow the normals'
// attributes.
TEST(CompareSurface, CoreTexelsAreTheTexelsTheCoreSamples) {
    LoadedBody core;
    ASSERT_NO_FATAL_FAILURE(test::load_with_surface("textured/numbered_cube.obj", core));
    for (const ShadeMode mode : {ShadeMode::flat, ShadeMode::gouraud, ShadeMode::phong}) {
        RenderOptions options;
        options.scene.mode = mode;
        options.scene.lighting.ambient_level = same_level(255);
        options.scene.lighting.ambient_k = same_k(Q15{kOneQ15});
        options.scene.lighting.light_count = 0;
        LevelFrame levels;
        ASSERT_TRUE(render_levels(core, options, levels));
        Frame frame;
        ASSERT_TRUE(render_frame(core, options, frame));
        std::vector<std::int32_t> texels;
        bool measured = false;
        ASSERT_TRUE(core_texels(core, options, levels.faces, texels, measured));
        ASSERT_TRUE(measured);
        const Texture& texture = core.body().textures[0];
        std::size_t textured = 0;
        for (std::size_t i = 0; i < frame.pixels.size(); ++i) {
            if (texels[2 * i] < 0) continue;
            ++textured;
            const std::size_t texel = static_cast<std::size_t>(texels[2 * i + 1]) *
                                          static_cast<std::size_t>(texture.width) +
                                      static_cast<std::size_t>(texels[2 * i]);
            ASSERT_EQ(frame.pixels[i], texture.texels[texel]) << i;
        }
        EXPECT_EQ(textured, static_cast<std::size_t>(std::count_if(levels.faces.begin(), levels.faces.end(),
                                                                   [](std::uint32_t f) { return f != kNoFace; })));
    }
}

// The figures can fail: a reference whose texture is upside down (v not flipped to image rows),
// or whose materials are swapped, is far off.
TEST(CompareSurface, AnUpsideDownTextureOrSwappedMaterialsAreFarOff) {
    LoadedBody core;
    ASSERT_NO_FATAL_FAILURE(test::load_with_surface("textured/numbered_cube.obj", core));
    ReferenceBody reference;
    ASSERT_EQ(reference_body_of(core, reference), Status::ok);
    ReferenceTexture& texture = reference.textures.at(0);
    const std::size_t row = static_cast<std::size_t>(texture.width);
    for (std::size_t y = 0; y < static_cast<std::size_t>(texture.height) / 2; ++y) {
        std::swap_ranges(texture.texels.begin() + static_cast<long>(y * row),
                         texture.texels.begin() + static_cast<long>((y + 1) * row),
                         texture.texels.end() - static_cast<long>((y + 1) * row));
    }
    CompareOptions options;
    CompareSummary s;
    ASSERT_TRUE(run_comparison(core, reference, options, s));
    EXPECT_LT(s.textured_fields.within_1, 0.7);  // the texel indices agree; the colours do not
    LoadedBody materials;
    ASSERT_NO_FATAL_FAILURE(test::load_with_surface("textured/three_materials.obj", materials));
    ASSERT_EQ(reference_body_of(materials, reference), Status::ok);
    ASSERT_GE(reference.materials.size(), 2u);
    std::swap(reference.materials[0], reference.materials[1]);
    ASSERT_TRUE(run_comparison(materials, reference, options, s));
    EXPECT_LT(s.fields.within_1, 0.8);
    EXPECT_GT(s.max_abs_err_shading, 50);
}

TEST(CompareSurface, JsonHasTheSurfaceFiguresOfASurfaceOnly) {
    const std::string cube = test::model_path("textured/numbered_cube.obj");
    for (const bool textured : {true, false}) {
        std::ostringstream out, err;
        const std::vector<std::string> args{textured ? cube : test::model_path("fer/kocka.obj"), "--size", "64x64",
                                            "--grid", "2"};
        const auto argv = views(args);
        ASSERT_EQ(run_compare(argv, out, err), 0) << err.str();
        const Json json = Json::parse(out.str());
        EXPECT_EQ(json.contains("surface"), textured);
        EXPECT_EQ(json.contains("fields"), textured);
        EXPECT_EQ(json.contains("texels"), textured);
        EXPECT_EQ(json["worst_eye"].contains("texels_far_ratio"), textured);
        if (!textured) continue;
        EXPECT_GT(json["fields"]["pixels"].get<int>(), 100);
        EXPECT_LE(json["textured_fields"]["max_step"].get<double>(), 1.0);
        EXPECT_EQ(json["texels"]["far_ratio"].get<double>(), 0.0);
    }
}

}  // namespace
}  // namespace fxr::host
