# Writes a C++ source holding the text of INPUT as a raw string literal, returned by FUNCTION in
# namespace fxr::host. Run as: cmake -DINPUT=... -DOUTPUT=... -DFUNCTION=... -P embed_file.cmake
file(READ "${INPUT}" text)
string(FIND "${text}" ")embedded\"" clash)
if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${INPUT} holds the raw-string delimiter")
endif()
file(WRITE "${OUTPUT}" "// Generated from ${INPUT} by host/platform/embed_file.cmake; do not edit.\n"
    "#include <string_view>\n\nnamespace fxr::host {\n\nstd::string_view ${FUNCTION}() {\n"
    "    static constexpr std::string_view text = R\"embedded(${text})embedded\";\n    return text;\n}\n\n}\n")
