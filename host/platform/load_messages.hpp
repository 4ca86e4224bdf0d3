// The loader's words for an error the core reports by its status and line alone (status_text),
// where one status covers several faults, or its words are those of another statement: a vt out of
// range is not "below 2^30", a newmtl without a name is not "before any newmtl". The line's
// statement is quoted where that says which fault it is.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include <fxr/status.hpp>

namespace fxr::host {

// The statement at line `number` (1-based) of OBJ or MTL text, as the core reads them
// (text_lines.hpp's LineReader: the logical line that starts there, continued lines and all).
// Empty where none starts there.
std::string_view text_line(std::string_view text, std::uint32_t number);

// A line quoted for a message: 'TEXT', its blanks at either end left out, control bytes as '?',
// at most 60 bytes (then "...").
std::string quoted_line(std::string_view line);

// The message for `status` at line `line` of OBJ text: status_text, or for a vt, vn, s or usemtl
// line what is wrong with it ("usemtl red: no material library defines it (a.mtl defines blue,
// green)"). `library_names` and `library_texts` are the found libraries' (the names usemtl looks in).
std::string obj_problem(Status status, std::string_view obj_text, std::uint32_t line,
                        std::span<const std::string_view> library_names = {},
                        std::span<const std::string_view> library_texts = {});

// The message for `status` at line `line` of MTL text: status_text, or for bad_statement which
// statement and why ("Kd takes one number (grey) or three (r g b): 'Kd 1 1'", "newmtl without a
// name", "map_Kd without a file", "Kd before any newmtl").
std::string mtl_problem(Status status, std::string_view mtl_text, std::uint32_t line);

}  // namespace fxr::host
