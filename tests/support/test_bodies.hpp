// Loading the test bodies in tests/data/models for integration tests.
#pragma once

#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "file_io.hpp"
#include "loaded_body.hpp"

namespace fxr::test {

inline std::string model_path(const std::string& name) { return std::string(FXR_TEST_DATA) + "/models/" + name; }

// Loads tests/data/models/NAME (e.g. "fer/teddy.obj"); fails the test on any error.
// The model `name` (under tests/data/models/), with its material libraries and textures.
inline void load_body(const std::string& name, host::LoadedBody& body, const BodyOptions& options = {},
                      const host::TextureOptions& textures = {}) {
    const auto text = host::read_file(model_path(name));
    ASSERT_TRUE(text) << text.error();
    const auto loaded = body.load(*text, model_path(name), options, textures);
    ASSERT_TRUE(loaded) << loaded.error();
}

// Loads tests/data/models/NAME with the material libraries and textures its files name, looked up
// beside it (a texture file of `textures`' own under tests/data/models too); fails the test on any error.
inline void load_with_surface(const std::string& name, host::LoadedBody& body, host::TextureOptions textures = {},
                              const BodyOptions& options = {}) {
    const std::string path = model_path(name);
    const auto text = host::read_file(path);
    ASSERT_TRUE(text) << text.error();
    if (textures.texture) textures.texture = model_path(*textures.texture);
    const auto loaded = body.load(*text, path, options, textures);
    ASSERT_TRUE(loaded) << loaded.error();
}

// A model's name as a test's name, which gtest allows only letters, digits and '_' in: every other
// character made '_' ("fer/teddy.obj": fer_teddy_obj).
inline std::string test_name_of(std::string model) {
    for (char& c : model)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return model;
}

// The names of a suite of tests with a model each (INSTANTIATE_TEST_SUITE_P's last argument).
inline std::string model_test_name(const testing::TestParamInfo<const char*>& param_info) {
    return test_name_of(param_info.param);
}

}  // namespace fxr::test
