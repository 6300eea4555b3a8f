# Scene description: meshes, procedural shapes, lights, the projector, scene files. No GL.
add_library(hl_scene STATIC mesh.cpp procedural.cpp scene.cpp scene_file.cpp scene_controls.cpp
                            projector.cpp gobo.cpp billboard.cpp scene_totals.cpp
                            mirror_planes.cpp)
hatchlight_layer(hl_scene)
target_link_libraries(hl_scene PUBLIC glm::glm hl_control PRIVATE hl_toml spdlog::spdlog)
target_compile_definitions(hl_scene PRIVATE
  HATCHLIGHT_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
# [environment]: probes read (PNG and .hdr through image/) and projected onto nine SH
# coefficients at load.
target_sources(hl_scene PRIVATE spherical_harmonics.cpp radiance_probe.cpp environment_probe.cpp)
target_link_libraries(hl_scene PRIVATE hl_util hl_image)
