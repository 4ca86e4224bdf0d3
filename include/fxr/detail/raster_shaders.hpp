// The shader interface the rasteriser calls at each covered pixel, and its one-intensity shaders
// (flat and Gouraud); shading.hpp has Phong and the perspective correction.
#pragma once

#include <array>
#include <cstdint>

#include <fxr/config.hpp>
#include <fxr/color.hpp>
#include <fxr/target.hpp>
#include <fxr/detail/raster_planes.hpp>
#include <fxr/detail/writer.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {

// Shaders: what each covered pixel that passes the depth test gets, from the triangle's
// interpolated attributes (RasterVertex::attribute[0 .. kAttributes), in their formats there, as
// int32; a shader with `static constexpr bool kWideValues = true` gets int64 values with
// kAttributeExtraBits more).
// A shader has `static constexpr std::size_t kAttributes` and `void shade(Writer&, index, attributes)`,
// and may have bind(Writer&): an object whose shade(index, attributes) does the same with what it
// writes prepared once per triangle.

// Constant shading: one level for the whole face.
struct FlatShader {
    static constexpr std::size_t kAttributes = 0;
    std::uint8_t level;
    template <typename Writer>
    void shade(Writer& out, std::size_t index, const std::array<std::int32_t, 0>&) const {
        out.put(index, level);
    }
    template <typename Writer>
    auto bind(Writer& out) const {
        struct Painter {
            decltype(pen_of(out, std::uint8_t{})) pen;  // the level's colour, looked up once
            void shade(std::size_t index, const std::array<std::int32_t, 0>&) const { pen.put(index); }
        };
        return Painter{pen_of(out, level)};
    }
};

// Gouraud shading of one channel: attribute 0 is the intensity, Q8.22 at the corners.
struct GouraudShader {
    static constexpr std::size_t kAttributes = 1;
    template <typename Writer>
    void shade(Writer& out, std::size_t index, const std::array<std::int32_t, 1>& a) const {
        out.put(index, detail::level_of_q22(a[0]));
    }
};

// Gouraud shading of three channels: attributes 0-2 are the R, G, B intensities, Q8.22.
struct GouraudRgbShader {
    static constexpr std::size_t kAttributes = 3;
    template <typename Writer>
    void shade(Writer& out, std::size_t index, const std::array<std::int32_t, 3>& a) const {
        using detail::level_of_q22;
        out.put_color(index, {level_of_q22(a[0]), level_of_q22(a[1]), level_of_q22(a[2])});
    }
};

// `shader` bound to `out` for one triangle: its bind() where it has one, else a forwarder.
template <typename Shader, typename Out>
struct BoundShader {
    const Shader& shader;
    Out& out;
    template <typename Values>
    void shade(std::size_t index, const Values& values) const {
        shader.shade(out, index, values);
    }
};
template <typename Shader, typename Out>
constexpr auto bind_shader(const Shader& shader, Out& out) {
    if constexpr (requires { shader.bind(out); }) {
        return shader.bind(out);
    } else {
        return BoundShader<Shader, Out>{shader, out};
    }
}

}  // namespace detail
FXR_END_NAMESPACE
