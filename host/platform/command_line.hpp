// The command line as fxr and fxr-panel read it. Each command lists its options in tables of
// OptionSpec (name, value, help line); the help text, the reading of "--name value" and
// "--name=value", and the "did you mean" of an unknown option all come from those tables. The
// command then applies the arguments in the order given (a preset, then options that override it;
// repeated --light in order), each value through its own parser (options.hpp).
#pragma once

#include <cstddef>
#include <initializer_list>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "result.hpp"

namespace fxr::host {

struct OptionSpec {
    std::string_view name;             // "--size"
    std::string_view value_name;       // the value as the help shows it ("WxH"); empty for a flag
    std::string_view help;             // the help text; '\n' starts another line of it
    std::string_view short_name = {};  // "-o", or none
};
using OptionTable = std::span<const OptionSpec>;

// One argument as read: an option of a table and its value, or an operand (a model's path).
struct Argument {
    const OptionSpec* option = nullptr;  // null for an operand
    std::string_view spelling;           // the option as typed ("-o" or "--output"), for messages
    std::string_view value;              // the option's value (empty for a flag), or the operand

    bool is(std::string_view name) const { return option != nullptr && option->name == name; }
    bool in(OptionTable table) const;
    // "bad value for SPELLING: 'VALUE'", which the caller completes with what is expected.
    std::string bad_value() const {
        return "bad value for " + std::string(spelling) + ": '" + std::string(value) + "'";
    }
};

// An option that a related command takes and this one does not: "option NAME REASON".
struct RefusedOption {
    std::string_view name;
    std::string_view reason;  // "is not for fxr compare: ..."
};

// Reads `args` against the tables, in order: "--name VALUE", "--name=VALUE", "-o VALUE", flags,
// and operands (anything not starting with '-'). Fails, with its message, on an unknown option (with
// the nearest known one when it is close: closest_name), a refused one, a missing value or a value
// given to a flag; `arguments` then holds those read before it.
Result<> read_arguments(std::span<const std::string_view> args, std::initializer_list<OptionTable> tables,
                        std::vector<Argument>& arguments, std::span<const RefusedOption> refused = {});

// The help lines of a table: "  -o, --output FILE     help", the help starting at `column` (or one
// space after a longer name) and its further lines indented to it.
std::string option_help(OptionTable table, std::size_t column = 24);

// The name among `names` nearest to `typed`, leading dashes aside, by edit distance (insertions,
// deletions, substitutions and swaps of neighbours): the first of the nearest, and only when it is
// at most one edit for every three characters of the longer of the two (a likely typo).
std::optional<std::string_view> closest_name(std::string_view typed, std::span<const std::string_view> names);

// " (did you mean NAME?)" for the closest of `names` to `typed`, or "" when none is close.
std::string did_you_mean(std::string_view typed, std::span<const std::string_view> names);

// A usage error as every fxr program reports it: "PROGRAM: PROBLEM", then one line pointing to
// "PROGRAM --help". Returns 2, the exit status of bad usage.
int usage_error(std::ostream& err, std::string_view program, std::string_view problem);

}  // namespace fxr::host
