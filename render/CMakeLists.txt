add_subdirectory(control)
add_subdirectory(reference)
add_subdirectory(bench)
if(HATCHLIGHT_HAVE_MR)
  add_subdirectory(mr)
endif()

# Pure CPU pieces of the look: testable without GL.
add_library(hl_tam STATIC npr/tonal_art_map.cpp npr/stroke_placement.cpp npr/style.cpp
                   npr/ink_tone.cpp npr/gaussian_kernel.cpp)
target_include_directories(hl_tam PUBLIC ${PROJECT_SOURCE_DIR}/render)
target_link_libraries(hl_tam PUBLIC glm::glm)

# Measuring the ink against the tone it was asked for (tests, the tone report). OpenCV blur.
if(HATCHLIGHT_HAVE_OPENCV_CORE AND HATCHLIGHT_HAVE_OPENCV_IMGPROC)
  add_library(hl_tone_reproduction STATIC npr/tone_reproduction.cpp)
  target_include_directories(hl_tone_reproduction PUBLIC ${PROJECT_SOURCE_DIR}/render)
  target_link_libraries(hl_tone_reproduction PUBLIC hl_tam
                        PRIVATE hatchlight::opencv_imgproc hatchlight::opencv_core)
endif()

# Scene description: meshes, procedural shapes, scene files. No GL.
add_library(hl_scene STATIC scene/mesh.cpp scene/procedural.cpp scene/scene.cpp
                            scene/scene_file.cpp scene/scene_controls.cpp scene/projector.cpp
                            scene/gobo.cpp scene/billboard.cpp)
target_include_directories(hl_scene PUBLIC ${PROJECT_SOURCE_DIR}/render)
target_link_libraries(hl_scene PUBLIC glm::glm hl_control PRIVATE PkgConfig::TOMLPP)
target_compile_definitions(hl_scene PRIVATE
  HATCHLIGHT_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

# Styles as data (config/styles.toml). No GL.
add_library(hl_style STATIC npr/style_file.cpp)
target_include_directories(hl_style PUBLIC ${PROJECT_SOURCE_DIR}/render)
target_link_libraries(hl_style PUBLIC hl_tam hl_scene hl_control PRIVATE PkgConfig::TOMLPP)

add_library(hl_image STATIC image/image_files.cpp)
target_include_directories(hl_image PUBLIC ${PROJECT_SOURCE_DIR}/render)
target_link_libraries(hl_image PRIVATE PNG::PNG)

# Pass invalidation and frame statistics: pure logic of the frame.
add_library(hl_frame_logic STATIC frame/pass_invalidation.cpp frame/frame_stats.cpp)
target_include_directories(hl_frame_logic PUBLIC ${PROJECT_SOURCE_DIR}/render)
target_link_libraries(hl_frame_logic PUBLIC hl_control spdlog::spdlog)

# Everything that talks to GL and EGL.
add_library(hl_render STATIC
  gl/program.cpp
  gl/pipeline_state.cpp
  gl/frame_timer.cpp
  platform/egl_context.cpp
  platform/display_loss.cpp
  platform/surfaceless_platform.cpp
  platform/device_platform.cpp
  platform/open_platform.cpp
  frame/gpu_scene.cpp
  frame/render_targets.cpp
  frame/gbuffer_pass.cpp
  frame/renderer.cpp
  frame/frame_settings.cpp
  frame/plate_composite_pass.cpp
  shadows/light_frustum_fit.cpp
  shadows/poisson_disc.cpp
  shadows/shadow_map_technique.cpp
  shadows/light_depth_map.cpp
  shadows/light_cube_depth_map.cpp
  shadows/pcss_technique.cpp
  shadows/area_samples.cpp
  shadows/area_light_technique.cpp
  shadows/edge_adjacency.cpp
  shadows/shadow_volume_geometry.cpp
  shadows/near_clip_volume.cpp
  shadows/shadow_volume_technique.cpp
  shadows/planar_receivers.cpp
  shadows/planar_technique.cpp
  shadows/technique_registry.cpp
  shadows/unshadowed_technique.cpp
  npr/tam_textures.cpp
  npr/hatching_pass.cpp
  npr/outline_pass.cpp
  npr/glow_pass.cpp
  app/exhibit.cpp)
target_include_directories(hl_render PUBLIC ${PROJECT_SOURCE_DIR}/render ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(hl_render PUBLIC hl_scene hl_tam hl_style hl_frame_logic hl_control hl_image
                      PkgConfig::EGL PkgConfig::GLES glm::glm spdlog::spdlog)
if(HATCHLIGHT_HAVE_GBM AND HATCHLIGHT_HAVE_DRM)
  target_sources(hl_render PRIVATE platform/kms_platform.cpp)
  target_compile_definitions(hl_render PRIVATE HATCHLIGHT_HAVE_KMS)
  target_link_libraries(hl_render PRIVATE PkgConfig::GBM PkgConfig::DRM)
endif()
file(GLOB HATCHLIGHT_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
     ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
hatchlight_embed_shaders(hl_render ${HATCHLIGHT_SHADERS})

add_executable(hatchlight app/main.cpp app/render_command.cpp app/run_command.cpp
                          app/kiosk_loop.cpp app/renderer_config.cpp app/scene_load.cpp
                          app/service_notifier.cpp app/attract_mode.cpp app/room_member.cpp
                          app/bench_command.cpp app/auto_technique.cpp)
target_link_libraries(hatchlight PRIVATE hl_render hl_ctl hl_reference_command hl_bench CLI11::CLI11
                      PkgConfig::TOMLPP hl_room hl_room_link)
if(HATCHLIGHT_HAVE_MR)
  target_compile_definitions(hatchlight PRIVATE HATCHLIGHT_HAVE_MR)
  target_link_libraries(hatchlight PRIVATE hl_mr_command)
endif()
# mode=mixed: plates from a video file or image sequence (the camera library's file source).
if(HATCHLIGHT_HAVE_MR AND HATCHLIGHT_HAVE_CAMERA)
  target_sources(hatchlight PRIVATE app/plate_feed.cpp)
  target_compile_definitions(hatchlight PRIVATE HATCHLIGHT_HAVE_MIXED)
  target_link_libraries(hatchlight PRIVATE hl_mr_plate hl_camera)
endif()
if(HATCHLIGHT_HAVE_SYSTEMD)
  target_compile_definitions(hatchlight PRIVATE HATCHLIGHT_HAVE_SYSTEMD)
  target_link_libraries(hatchlight PRIVATE PkgConfig::SYSTEMD)
endif()
