# Embeds text files (GLSL sources, CSV tables) into a generated C++ source at build
# time, so the library needs no files at run time. Each file becomes
#   extern const char <symbol>[];   with symbol "k" + CamelCase(file name without dots)
# e.g. shaders/passes/sky.frag.glsl -> kSkyFragGlsl. The list of symbols is declared by
# the caller's own header. With TABLE <name>, the file also defines
#   struct EmbeddedFile { const char* name; const char* text; };
#   extern const EmbeddedFile <name>[]; extern const int <name>Count;
# listing every file by its name (without directories).
set(_ATMOSPHERE_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_one.cmake)

function(atmosphere_embed_files out_cpp)
  cmake_parse_arguments(EMBED "" "TABLE" "" ${ARGN})
  set(inputs ${EMBED_UNPARSED_ARGUMENTS})
  add_custom_command(
    OUTPUT ${out_cpp}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out_cpp} "-DINPUTS=${inputs}" "-DTABLE=${EMBED_TABLE}"
            -P ${_ATMOSPHERE_EMBED_SCRIPT}
    DEPENDS ${inputs} ${_ATMOSPHERE_EMBED_SCRIPT}
    COMMENT "Embedding ${out_cpp}"
    VERBATIM)
endfunction()
