// Loading the test bodies in tests/data/models for integration tests.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "file_io.hpp"
#include "loaded_body.hpp"

namespace fxr::test {

inline std::string model_path(const std::string& name) { return std::string(FXR_TEST_DATA) + "/models/" + name; }

// Loads tests/data/models/NAME (e.g. "fer/teddy.obj"); fails the test on any error.
inline void load_body(const std::string& name, host::LoadedBody& body, const BodyOptions& options = {}) {
    std::string text, error;
    ASSERT_TRUE(host::read_file(model_path(name), text, error)) << error;
    ASSERT_TRUE(body.load(text, name, error, options)) << error;
}

} // namespace fxr::test
