// A test body in both renderers, for the tests that compare the integer core with the float
// reference: the core's LoadedBody and the reference's own reading of the same file.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "file_io.hpp"
#include "loaded_body.hpp"
#include "reference/mesh.hpp"
#include "test_bodies.hpp"

namespace fxr::test {

// Loads tests/data/models/NAME into `core` and `reference`; fails the test on any error (call it
// in ASSERT_NO_FATAL_FAILURE).
inline void load_both(const std::string& name, host::LoadedBody& core, host::ReferenceBody& reference) {
    load_body(name, core);
    const auto text = host::read_file(model_path(name));
    ASSERT_TRUE(text) << text.error();
    const auto loaded = host::load_reference_body(*text, name, reference);
    ASSERT_TRUE(loaded) << loaded.error();
}

}  // namespace fxr::test
