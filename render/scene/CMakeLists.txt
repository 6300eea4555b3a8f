# Scene description: meshes, procedural shapes, lights, the projector, scene files, model files
# (imported, repaired and cached). No GL.
add_library(hl_scene STATIC mesh.cpp procedural.cpp scene.cpp scene_file.cpp scene_controls.cpp
                            projector.cpp gobo.cpp billboard.cpp scene_totals.cpp mirror_planes.cpp
                            content_hash.cpp
                            mesh_topology.cpp mesh_repair.cpp mesh_normals.cpp mesh_curvature.cpp
                            model_hatch_coordinates.cpp model_cache.cpp model_loading.cpp
                            model_object.cpp detail_budget.cpp model_detail.cpp model_detail_cache.cpp
                            model_import_child.cpp picture_file.cpp)
# The import library stays in its backend file; without it a model is refused with the reason.
if(HATCHLIGHT_HAVE_ASSIMP)
  target_sources(hl_scene PRIVATE model_import_assimp.cpp)
  target_link_libraries(hl_scene PRIVATE PkgConfig::ASSIMP)
else()
  target_sources(hl_scene PRIVATE model_import_none.cpp)
endif()
# meshoptimizer stays in its backend file; without it imported models are drawn as loaded.
if(HATCHLIGHT_HAVE_MESHOPTIMIZER)
  target_sources(hl_scene PRIVATE mesh_simplify_meshopt.cpp)
  target_link_libraries(hl_scene PRIVATE meshoptimizer::meshoptimizer)
else()
  target_sources(hl_scene PRIVATE mesh_simplify_none.cpp)
endif()
hatchlight_layer(hl_scene)
# image: the model cache's atomic writes (image_files.h), the probes' PNG and .hdr decoding.
target_link_libraries(hl_scene PUBLIC glm::glm hl_control PRIVATE hl_toml hl_util hl_image
                      spdlog::spdlog)
target_compile_definitions(hl_scene PRIVATE
  HATCHLIGHT_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
# [environment]: probes read (PNG and .hdr through image/) and projected onto nine SH
# coefficients at load.
target_sources(hl_scene PRIVATE spherical_harmonics.cpp radiance_probe.cpp environment_probe.cpp)
