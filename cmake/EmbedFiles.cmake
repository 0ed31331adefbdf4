# Embeds text files (GLSL sources, CSV tables) into a generated C++ source at build
# time, so the library needs no files at run time. Each file becomes
#   extern const char <symbol>[];   with symbol "k" + CamelCase(file name without dots)
# e.g. shaders/sky.frag.glsl -> kSkyFragGlsl. The list of symbols is declared by the
# caller's own header.
set(_ATMOSPHERE_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_one.cmake)

function(atmosphere_embed_files out_cpp)
  set(inputs ${ARGN})
  add_custom_command(
    OUTPUT ${out_cpp}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out_cpp} "-DINPUTS=${inputs}" -P ${_ATMOSPHERE_EMBED_SCRIPT}
    DEPENDS ${inputs} ${_ATMOSPHERE_EMBED_SCRIPT}
    COMMENT "Embedding ${out_cpp}"
    VERBATIM)
endfunction()
