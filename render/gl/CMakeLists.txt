# RAII wrappers over GLES 3.0 objects, programs built from the embedded shaders, GPU timing.
# Knows no EGL platform, scene or technique.
add_library(hl_gl STATIC program.cpp pipeline_state.cpp frame_timer.cpp extensions.cpp)
hatchlight_layer(hl_gl)
target_link_libraries(hl_gl PUBLIC PkgConfig::GLES glm::glm hl_util PRIVATE PkgConfig::EGL spdlog::spdlog)
file(GLOB HATCHLIGHT_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
     ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
hatchlight_embed_shaders(hl_gl ${HATCHLIGHT_SHADERS})
