// Result<T>: what a fallible host function returns (fxr, fxr-panel, the benchmarks' and tests'
// loaders): a value (none for Result<>, a bare success) or a problem, the message for the user as
// the program prints it ("PATH: reason", "bad value for --size: 'x' (want WxH)"). It is the host's
// counterpart of the core's fxr::Status, which carries no message (the core has no heap). A success
// reads as one: `if (!r) return fail(r.error());`, `ASSERT_TRUE(r) << r.error();`. [[nodiscard]]:
// a problem is not dropped unread.
//
// Its interface is the part of C++23's std::expected<T, std::string> this code uses (has_value(),
// explicit operator bool, value(), operator* and ->, error(); a failure made with fail(), that is
// std::unexpected), so that it becomes
//     template <typename T = void> using Result = std::expected<T, std::string>;
//     inline std::unexpected<std::string> fail(std::string message) { return std::unexpected(std::move(message)); }
// once C++23 is the floor. It is written here because the floor is C++20: GCC 12's <expected>
// declares std::expected only under -std=c++23, and with the fuzz preset's clang-14 on libstdc++ 12
// it is never declared (that <expected> wants __cpp_concepts >= 202002L; clang-14 defines 201907L
// even under -std=c++2b).
//
// Contract: value() and operator* / -> want a success, error() a failure (asserted; std::expected's
// value() throws instead). Where assertions are off (NDEBUG), error() of a success is an empty
// string, so that a test comparing the message of what should have failed fails cleanly (std::expected
// leaves that undefined).
#pragma once

#include <cassert>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

namespace fxr::host {

// A failure on its way into a Result (std::unexpected<std::string>): `return fail("...");`.
class Unexpected {
public:
    explicit Unexpected(std::string error) : error_(std::move(error)) {}
    const std::string& error() const& { return error_; }
    std::string&& error() && { return std::move(error_); }

private:
    std::string error_;
};

// The failure whose problem is `message`.
inline Unexpected fail(std::string message) { return Unexpected(std::move(message)); }

// A value of T, or a problem.
template <typename T = void>
class [[nodiscard]] Result {
public:
    using value_type = T;
    using error_type = std::string;

    // A success holding `value` (any U that T is constructible from, as std::expected's).
    template <typename U = T>
    requires(std::is_constructible_v<T, U&&> && !std::is_same_v<std::remove_cvref_t<U>, Result> &&
             !std::is_same_v<std::remove_cvref_t<U>, Unexpected>) Result(U&& value)
        : state_(std::in_place_index<0>, std::forward<U>(value)) {}
    // A failure.
    Result(Unexpected failure) : state_(std::in_place_index<1>, std::move(failure).error()) {}

    bool has_value() const { return state_.index() == 0; }
    explicit operator bool() const { return has_value(); }

    T& value() & { return *value_pointer(); }
    const T& value() const& { return *value_pointer(); }
    T&& value() && { return std::move(*value_pointer()); }
    T& operator*() & { return *value_pointer(); }
    const T& operator*() const& { return *value_pointer(); }
    T&& operator*() && { return std::move(*value_pointer()); }
    T* operator->() { return value_pointer(); }
    const T* operator->() const { return value_pointer(); }

    const std::string& error() const& {
        const std::string* held = error_pointer();
        return held != nullptr ? *held : no_error();
    }
    std::string error() && {
        std::string* held = error_pointer();
        return held != nullptr ? std::move(*held) : std::string();
    }

private:
    T* value_pointer() {
        assert(has_value());
        return std::get_if<0>(&state_);
    }
    const T* value_pointer() const {
        assert(has_value());
        return std::get_if<0>(&state_);
    }
    const std::string* error_pointer() const {
        assert(!has_value());
        return std::get_if<1>(&state_);
    }
    std::string* error_pointer() {
        assert(!has_value());
        return std::get_if<1>(&state_);
    }
    static const std::string& no_error() {
        static const std::string none;
        return none;
    }

    std::variant<T, std::string> state_;  // index 0: the value; 1: the problem
};

// A bare success (default-constructed: `return {};`), or a problem.
template <>
class [[nodiscard]] Result<void> {
public:
    using value_type = void;
    using error_type = std::string;

    Result() = default;
    Result(Unexpected failure) : error_(std::move(failure).error()), failed_(true) {}

    bool has_value() const { return !failed_; }
    explicit operator bool() const { return has_value(); }
    void value() const { assert(has_value()); }

    const std::string& error() const& {
        assert(!has_value());
        return error_;
    }
    std::string error() && {
        assert(!has_value());
        return std::move(error_);
    }

private:
    std::string error_;    // the problem; empty on a success
    bool failed_ = false;  // a problem is held (a problem's text may itself be empty)
};

}  // namespace fxr::host
