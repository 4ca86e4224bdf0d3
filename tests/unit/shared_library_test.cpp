// host::SharedLibrary and OptionalLibrary (host/platform/shared_library.hpp): a library opened and
// a function taken from it and called; a missing library or function fails with dlerror's line;
// an optional library's failure is the user's one line naming the package, and its variable loads
// another file in its place. libm.so.6 stands for a real library (libstdc++ has it loaded).
#include "shared_library.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>
#include <utility>

namespace fxr::host {
namespace {

using Cos = double (*)(double);

constexpr OptionalLibrary kMissing{"libfxr-missing.so.0", "fxr-missing-package", "FXR_TEST_LOAD_MISSING"};

TEST(SharedLibrary, TakesAFunctionAndCallsIt) {
    Result<SharedLibrary> libm = SharedLibrary::open("libm.so.6");
    ASSERT_TRUE(libm) << libm.error();
    const Result<Cos> cosine = libm->symbol<Cos>("cos");
    ASSERT_TRUE(cosine) << cosine.error();
    EXPECT_EQ((*cosine)(0.0), 1.0);
    // Moved, the library stays open: the function still runs.
    SharedLibrary moved = std::move(*libm);
    const Result<Cos> again = moved.symbol<Cos>("cos");
    ASSERT_TRUE(again) << again.error();
    EXPECT_EQ(*again, *cosine);
}

TEST(SharedLibrary, AMissingLibraryOrFunctionIsDlerrorsLine) {
    const Result<SharedLibrary> missing = SharedLibrary::open("libfxr-missing.so.0");
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error(), "libfxr-missing.so.0: cannot open shared object file: No such file or directory");
    Result<SharedLibrary> libm = SharedLibrary::open("libm.so.6");
    ASSERT_TRUE(libm) << libm.error();
    const Result<Cos> none = libm->symbol<Cos>("fxr_no_such_function");
    ASSERT_FALSE(none);
    EXPECT_NE(none.error().find("undefined symbol: fxr_no_such_function"), std::string::npos) << none.error();
}

TEST(OptionalLibrary, AMissingOneNamesThePackageInOneLine) {
    ASSERT_EQ(std::getenv("FXR_TEST_LOAD_MISSING"), nullptr);
    const Result<SharedLibrary> missing = kMissing.open();
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error(),
              "cannot load libfxr-missing.so.0 (install fxr-missing-package): cannot open shared object file: No such "
              "file or directory");
}

TEST(OptionalLibrary, ItsVariableNamesTheFileToLoad) {
    ASSERT_EQ(setenv("FXR_TEST_LOAD_MISSING", "libm.so.6", 1), 0);
    EXPECT_EQ(kMissing.file_to_load(), "libm.so.6");
    Result<SharedLibrary> libm = kMissing.open();
    ASSERT_TRUE(libm) << libm.error();
    Cos cosine = nullptr;
    ASSERT_TRUE(kMissing.take(*libm, "cos", cosine));
    EXPECT_EQ(cosine(0.0), 1.0);
    const Result<> none = kMissing.take(*libm, "fxr_no_such_function", cosine);
    ASSERT_FALSE(none);
    EXPECT_TRUE(none.error().starts_with("cannot load libm.so.6 (install fxr-missing-package): ")) << none.error();
    EXPECT_EQ(none.error().find('\n'), std::string::npos);
    // Empty is unset.
    ASSERT_EQ(setenv("FXR_TEST_LOAD_MISSING", "", 1), 0);
    EXPECT_EQ(kMissing.file_to_load(), "libfxr-missing.so.0");
    ASSERT_EQ(unsetenv("FXR_TEST_LOAD_MISSING"), 0);
}

}  // namespace
}  // namespace fxr::host
