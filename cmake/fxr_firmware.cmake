# What the project asks of code without an OS, and the recipe of a bare-metal program, once:
# included by the top-level CMakeLists.txt on a Generic (no-OS) toolchain (toolchain/arm-none-eabi-*),
# and by the programs of firmware/ before they add the top level to their own project, so that their
# code and the core's are compiled alike.
include_guard(GLOBAL)

# For every target of the including directory and those below it (the core, the drivers, the twin,
# the programs):
# -fno-exceptions -fno-rtti: no unwinder, no type_info, no __cxa_* runtime on the target.
# -fno-threadsafe-statics: no guard calls for function-local statics (one thread, no RTOS).
# -ffunction-sections -fdata-sections: one section per function/object, so the link with
#                   --gc-sections (fxr_add_firmware) drops what the program does not use.
add_compile_options(-ffunction-sections -fdata-sections
                    $<$<COMPILE_LANGUAGE:CXX>:-fno-exceptions> $<$<COMPILE_LANGUAGE:CXX>:-fno-rtti>
                    $<$<COMPILE_LANGUAGE:CXX>:-fno-threadsafe-statics>)

# This folder, for fxr_bake_bodies's template wherever the functions are called from.
set(FXR_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR} CACHE INTERNAL "fxr's cmake/ folder")

# fxr_bake_bodies(TARGET target HEADERS header... [TEMPLATE file] [TWIN_HEADERS header...])
#
# Writes the table of baked bodies TARGET includes: TEMPLATE (default cmake/baked_bodies.hpp.in)
# filled in and written, without its .in, to ${CMAKE_CURRENT_BINARY_DIR}/TARGET.bodies/, which goes
# on TARGET's include path. HEADERS are what `fxr bake MODEL.obj -o NAME.h --name NAME` wrote
# (absolute paths; each NAME.h declares fxr::baked::NAME). The template's variables:
#   FXR_BAKED_INCLUDES   an #include line per header of HEADERS
#   FXR_TWIN_INCLUDES    an #include line per header of TWIN_HEADERS (empty without them)
#   FXR_BAKED_ENTRIES    a table entry per body: {"NAME", &fxr::baked::NAME::body}, or with
#                        TWIN_HEADERS {"NAME", &fxr::baked_twin::NAME::body, &fxr::baked::NAME::body}
#   FXR_BAKED_VERTEX_COUNTS, FXR_BAKED_TRIANGLE_COUNTS   the entries' vertex and triangle counts,
#                        separated by ", " (for std::max)
# TWIN_HEADERS are what bench's `fxr_bake_twin MODEL.obj NAME.h NAME` wrote (fxr::baked_twin::NAME),
# each with a core body of its name in HEADERS (firmware/fxr-m3's twin compares the two).
function(fxr_bake_bodies)
    cmake_parse_arguments(PARSE_ARGV 0 arg "" "TARGET;TEMPLATE" "HEADERS;TWIN_HEADERS")
    if(NOT arg_HEADERS)
        message(FATAL_ERROR "fxr_bake_bodies(${arg_TARGET}): no baked bodies (is FXR_BODY_HEADERS empty?): bake at "
                            "least one with the host's `fxr bake MODEL.obj -o NAME.h --name NAME` and pass "
                            "-DFXR_BODY_HEADERS=/path/NAME.h")
    endif()
    if(NOT arg_TEMPLATE)
        set(arg_TEMPLATE ${FXR_CMAKE_DIR}/baked_bodies.hpp.in)
    endif()
    set(FXR_BAKED_INCLUDES "")
    set(FXR_TWIN_INCLUDES "")
    set(FXR_BAKED_ENTRIES "")
    set(_vertex_counts "")
    set(_triangle_counts "")
    set(_core_names "")
    foreach(_header IN LISTS arg_HEADERS)
        if(NOT IS_ABSOLUTE ${_header} OR NOT EXISTS ${_header})
            message(FATAL_ERROR "fxr_bake_bodies(${arg_TARGET}): ${_header} is not the absolute path of a file")
        endif()
        get_filename_component(_name ${_header} NAME_WE)
        list(APPEND _core_names ${_name})
        string(APPEND FXR_BAKED_INCLUDES "#include \"${_header}\"\n")
        if(NOT arg_TWIN_HEADERS)
            string(APPEND FXR_BAKED_ENTRIES "    {\"${_name}\", &fxr::baked::${_name}::body},\n")
            list(APPEND _vertex_counts "fxr::baked::${_name}::vertex_count")
            list(APPEND _triangle_counts "fxr::baked::${_name}::triangle_count")
        endif()
    endforeach()
    foreach(_header IN LISTS arg_TWIN_HEADERS)
        if(NOT IS_ABSOLUTE ${_header} OR NOT EXISTS ${_header})
            message(FATAL_ERROR "fxr_bake_bodies(${arg_TARGET}): ${_header} is not the absolute path of a file")
        endif()
        get_filename_component(_name ${_header} NAME_WE)
        if(NOT _name IN_LIST _core_names)
            message(FATAL_ERROR "fxr_bake_bodies(${arg_TARGET}): ${_header} has no core body of its name in HEADERS")
        endif()
        string(APPEND FXR_TWIN_INCLUDES "#include \"${_header}\"\n")
        string(APPEND FXR_BAKED_ENTRIES
               "    {\"${_name}\", &fxr::baked_twin::${_name}::body, &fxr::baked::${_name}::body},\n")
        list(APPEND _vertex_counts "std::size(fxr::baked_twin::${_name}::positions)")
        list(APPEND _triangle_counts "std::size(fxr::baked_twin::${_name}::triangles)")
    endforeach()
    list(JOIN _vertex_counts ", " FXR_BAKED_VERTEX_COUNTS)
    list(JOIN _triangle_counts ", " FXR_BAKED_TRIANGLE_COUNTS)
    get_filename_component(_output ${arg_TEMPLATE} NAME)
    string(REGEX REPLACE "\\.in$" "" _output ${_output})
    set(_dir ${CMAKE_CURRENT_BINARY_DIR}/${arg_TARGET}.bodies)
    configure_file(${arg_TEMPLATE} ${_dir}/${_output} @ONLY)
    target_include_directories(${arg_TARGET} PRIVATE ${_dir})
endfunction()

# fxr_add_firmware(NAME [LINKER_SCRIPT file] SOURCES source... [LIBRARIES library...]
#                  [BODIES header...])
#
# NAME.elf, a whole bare-metal program, linked without a C++ runtime: it and the core use no
# exceptions, RTTI, heap or iostreams, so -nodefaultlibs, with newlib's libc
# for memcpy/memset/strcmp and libgcc for the 64-bit division helpers (and the soft-float ones of a
# float program); -nostartfiles, for the start-up code is the program's own (a board's, in
# firmware/boards/cortex-m/startup.cpp, or the example's); --gc-sections drops what it does not
# use; NAME.map beside it. (Debian's arm-none-eabi libstdc++.a is a package of its own,
# libstdc++-arm-none-eabi-newlib, 1.5 GB installed, that a firmware build need not install.)
# LINKER_SCRIPT: the memory map, for a program on no board of firmware/boards (whose targets carry
# their own). LIBRARIES: linked before libc and libgcc (fxr::core, a board, the drivers). BODIES:
# the headers of baked bodies, the program's baked_bodies.hpp (fxr_bake_bodies). Compiled with the
# project's warnings (fxr_warnings).
function(fxr_add_firmware name)
    cmake_parse_arguments(PARSE_ARGV 1 arg "" "LINKER_SCRIPT" "SOURCES;LIBRARIES;BODIES")
    add_executable(${name} ${arg_SOURCES})
    set_target_properties(${name} PROPERTIES SUFFIX .elf)
    if(arg_LINKER_SCRIPT)
        set_target_properties(${name} PROPERTIES LINK_DEPENDS ${arg_LINKER_SCRIPT})
        target_link_options(${name} PRIVATE -T ${arg_LINKER_SCRIPT})
    endif()
    target_link_options(${name} PRIVATE -nostartfiles -nodefaultlibs -Wl,--gc-sections
                        -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map)
    target_link_libraries(${name} PRIVATE ${arg_LIBRARIES} c gcc fxr_warnings)
    if(arg_BODIES OR "BODIES" IN_LIST arg_KEYWORDS_MISSING_VALUES)
        fxr_bake_bodies(TARGET ${name} HEADERS ${arg_BODIES})
    endif()
endfunction()
