// host::Result (host/platform/result.hpp): a success reads as one, a failure carries its message
// unchanged, and a value moves through without copies of its own.
#include "result.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>

namespace fxr::host {
namespace {

Result<> checked(bool ok) {
    if (!ok) return fail("PATH: not a regular file");
    return {};
}

Result<int> halved(int n) {
    if (n % 2 != 0) return fail("odd: " + std::to_string(n));
    return n / 2;
}

// A failure passed on through a function of another value type, its message as it came.
Result<std::string> described(int n) {
    const Result<int> half = halved(n);
    if (!half) return fail(half.error());
    return "half is " + std::to_string(*half);
}

TEST(Result, VoidSuccessIsTrue) {
    const Result<> r = checked(true);
    EXPECT_TRUE(r);
    EXPECT_TRUE(r.has_value());
    r.value();
}

TEST(Result, VoidFailureCarriesItsMessage) {
    const Result<> r = checked(false);
    EXPECT_FALSE(r);
    EXPECT_FALSE(r.has_value());
    EXPECT_EQ(r.error(), "PATH: not a regular file");
}

TEST(Result, DefaultIsSuccess) {
    const Result<> r;
    EXPECT_TRUE(r);
}

TEST(Result, EmptyMessageIsStillFailure) {
    const Result<> r = fail("");
    EXPECT_FALSE(r);
    EXPECT_EQ(r.error(), "");
}

TEST(Result, ValueSuccess) {
    const Result<int> r = halved(42);
    ASSERT_TRUE(r) << r.error();
    EXPECT_EQ(r.value(), 21);
    EXPECT_EQ(*r, 21);
}

TEST(Result, ValueFailure) {
    const Result<int> r = halved(7);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error(), "odd: 7");
}

TEST(Result, FailurePassesThroughAnotherType) {
    const Result<std::string> ok = described(10);
    ASSERT_TRUE(ok) << ok.error();
    EXPECT_EQ(*ok, "half is 5");
    EXPECT_EQ(ok->size(), 9u);
    const Result<std::string> bad = described(3);
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error(), "odd: 3");
}

// A string value and a string problem are told apart (the value is not taken for a message).
TEST(Result, StringValueIsNotAProblem) {
    const Result<std::string> r = std::string("PATH: reason");
    ASSERT_TRUE(r);
    EXPECT_EQ(*r, "PATH: reason");
}

TEST(Result, MoveOnlyValueMovesOut) {
    Result<std::unique_ptr<int>> r = std::make_unique<int>(5);
    ASSERT_TRUE(r);
    const std::unique_ptr<int> owned = std::move(r).value();
    ASSERT_NE(owned, nullptr);
    EXPECT_EQ(*owned, 5);
}

TEST(Result, ErrorMovesOut) {
    Result<> r = fail("a long message that a copy would allocate for");
    const std::string message = std::move(r).error();
    EXPECT_EQ(message, "a long message that a copy would allocate for");
}

}  // namespace
}  // namespace fxr::host
