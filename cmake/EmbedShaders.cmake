# volfuse_embed_shaders(TARGET BASE_DIR FILES...)
# Turns GLSL files into raw string literals compiled into TARGET, so the binary
# runs from anywhere. At run time gl::shader_source("raycast/raycast.frag") finds
# them by their path relative to BASE_DIR (VOLFUSE_SHADER_DIR overrides, for
# quick iteration without rebuilding).
function(volfuse_embed_shaders target base_dir)
    set(out ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
    set(abs_files "")
    foreach(f ${ARGN})
        list(APPEND abs_files ${base_dir}/${f})
    endforeach()
    add_custom_command(
        OUTPUT ${out}
        COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DBASE=${base_dir} "-DFILES=${ARGN}"
                -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders_script.cmake
        DEPENDS ${abs_files} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders_script.cmake
        COMMENT "Embedding shaders"
        VERBATIM)
    target_sources(${target} PRIVATE ${out})
endfunction()
