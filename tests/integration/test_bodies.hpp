// Loading the test bodies in tests/data/models for integration tests.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "file_io.hpp"
#include "loaded_body.hpp"

namespace fxr::test {

inline std::string model_path(const std::string& name) { return std::string(FXR_TEST_DATA) + "/models/" + name; }

// Loads tests/data/models/NAME (e.g. "fer/teddy.obj"); fails the test on any error.
// The model `name` (under tests/data/models/), with its material libraries and textures.
inline void load_body(const std::string& name, host::LoadedBody& body, const BodyOptions& options = {},
                      const host::TextureOptions& textures = {}) {
    std::string text, error;
    ASSERT_TRUE(host::read_file(model_path(name), text, error)) << error;
    ASSERT_TRUE(body.load(text, model_path(name), error, options, textures)) << error;
}

} // namespace fxr::test
