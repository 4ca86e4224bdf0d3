#include "command_line.hpp"

#include <algorithm>
#include <ostream>

namespace fxr::host {

bool Argument::in(OptionTable table) const {
    return std::any_of(table.begin(), table.end(), [this](const OptionSpec& spec) { return &spec == option; });
}

namespace {

const OptionSpec* find_option(std::string_view name, std::initializer_list<OptionTable> tables) {
    for (const OptionTable table : tables) {
        for (const OptionSpec& spec : table) {
            if (spec.name == name || (!spec.short_name.empty() && spec.short_name == name)) return &spec;
        }
    }
    return nullptr;
}

std::string unknown_option(std::string_view name, std::initializer_list<OptionTable> tables) {
    std::vector<std::string_view> names;
    for (const OptionTable table : tables) {
        for (const OptionSpec& spec : table) {
            names.push_back(spec.name);
            if (!spec.short_name.empty()) names.push_back(spec.short_name);
        }
    }
    return "unknown option " + std::string(name) + did_you_mean(name, names);
}

// The optimal string alignment distance: Levenshtein's edits and swaps of two neighbours.
std::size_t edit_distance(std::string_view a, std::string_view b) {
    const std::size_t columns = b.size() + 1;
    std::vector<std::size_t> d((a.size() + 1) * columns);
    const auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * columns + j]; };
    for (std::size_t i = 0; i <= a.size(); ++i) at(i, 0) = i;
    for (std::size_t j = 0; j <= b.size(); ++j) at(0, j) = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t substitution = a[i - 1] == b[j - 1] ? 0 : 1;
            at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + substitution});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
            }
        }
    }
    return at(a.size(), b.size());
}

std::string_view without_dashes(std::string_view name) {
    return name.substr(std::min(name.find_first_not_of('-'), name.size()));
}

}  // namespace

Result<> read_arguments(std::span<const std::string_view> args, std::initializer_list<OptionTable> tables,
                        std::vector<Argument>& arguments, std::span<const RefusedOption> refused) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string_view arg = args[i];
        if (arg.empty() || arg[0] != '-' || arg == "-") {  // "-": standard input, a file name
            arguments.push_back({nullptr, {}, arg});
            continue;
        }
        // "--name=VALUE": the value after the first '=' (short options take theirs apart).
        const std::size_t equals = arg.starts_with("--") ? arg.find('=') : std::string_view::npos;
        const std::string_view name = arg.substr(0, equals);
        const OptionSpec* spec = find_option(name, tables);
        if (spec == nullptr && equals != std::string_view::npos && (name == "--help" || name == "--version")) {
            return fail("option " + std::string(name) + " takes no value");  // the program reads them before any table
        }
        if (spec == nullptr) {
            const auto no =
                std::find_if(refused.begin(), refused.end(), [&](const RefusedOption& r) { return r.name == name; });
            if (no != refused.end()) return fail("option " + std::string(name) + " " + std::string(no->reason));
            return fail(unknown_option(name, tables));
        }
        if (spec->value_name.empty()) {
            if (equals != std::string_view::npos) return fail("option " + std::string(name) + " takes no value");
            arguments.push_back({spec, name, {}});
        } else if (equals != std::string_view::npos) {
            arguments.push_back({spec, name, arg.substr(equals + 1)});
        } else if (i + 1 == args.size()) {
            return fail("option " + std::string(name) + " needs a value");
        } else {
            arguments.push_back({spec, name, args[++i]});
        }
    }
    return {};
}

std::string option_help(OptionTable table, std::size_t column) {
    std::string text;
    for (const OptionSpec& spec : table) {
        std::string line = "  ";
        if (!spec.short_name.empty()) line.append(spec.short_name).append(", ");
        line.append(spec.name);
        if (!spec.value_name.empty()) line.append(" ").append(spec.value_name);
        line.append(line.size() < column ? column - line.size() : 1, ' ');
        std::string_view help = spec.help;
        for (std::size_t end = help.find('\n'); end != std::string_view::npos; end = help.find('\n')) {
            line.append(help.substr(0, end)).append("\n").append(column, ' ');
            help.remove_prefix(end + 1);
        }
        text.append(line).append(help).append("\n");
    }
    return text;
}

std::optional<std::string_view> closest_name(std::string_view typed, std::span<const std::string_view> names) {
    const std::string_view bare = without_dashes(typed);
    std::optional<std::string_view> closest;
    std::size_t closest_distance = 0;
    for (const std::string_view name : names) {
        const std::string_view candidate = without_dashes(name);
        const std::size_t distance = edit_distance(bare, candidate);
        if (3 * distance > std::max(bare.size(), candidate.size())) continue;
        if (!closest || distance < closest_distance) {
            closest = name;
            closest_distance = distance;
        }
    }
    return closest;
}

std::string did_you_mean(std::string_view typed, std::span<const std::string_view> names) {
    const auto name = closest_name(typed, names);
    return name ? " (did you mean " + std::string(*name) + "?)" : std::string();
}

int usage_error(std::ostream& err, std::string_view program, std::string_view problem) {
    err << program << ": " << problem << "\nTry '" << program << " --help' for more information.\n";
    return 2;
}

}  // namespace fxr::host
