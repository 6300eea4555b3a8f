# Embeds GLSL sources from shaders/ into a generated C++ source, so the binaries carry
# their shaders and a compile error can still name the original file.
function(hatchlight_embed_shaders target)
  set(out_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
  set(inputs ${ARGN})
  # A ';' list would split the command line; pass the paths '|'-separated.
  string(REPLACE ";" "|" joined "${inputs}")
  add_custom_command(
    OUTPUT ${out_cpp}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out_cpp} "-DINPUTS=${joined}"
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
    DEPENDS ${inputs} ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
    COMMENT "Embedding shaders"
    VERBATIM)
  target_sources(${target} PRIVATE ${out_cpp})
endfunction()
