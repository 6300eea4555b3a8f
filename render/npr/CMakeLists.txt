# The pen-and-ink look. npr/ reads the visibility texture only, never a technique.

# Pure CPU pieces: tonal art maps, stroke placement, styles, ink tone. Testable without GL.
add_library(hl_tam STATIC tonal_art_map.cpp tam_upload.cpp stroke_placement.cpp ink_windows.cpp
                          style.cpp ink_tone.cpp
                          gaussian_kernel.cpp)
hatchlight_layer(hl_tam)
target_link_libraries(hl_tam PUBLIC glm::glm PRIVATE hl_image)

# Measuring the ink against the tone it was asked for (tests, the tone report). OpenCV blur.
if(HATCHLIGHT_HAVE_OPENCV_CORE AND HATCHLIGHT_HAVE_OPENCV_IMGPROC)
  add_library(hl_tone_reproduction STATIC tone_reproduction.cpp)
  hatchlight_layer(hl_tone_reproduction)
  target_link_libraries(hl_tone_reproduction PUBLIC hl_tam
                        PRIVATE hatchlight::opencv_imgproc hatchlight::opencv_core)
endif()

# Styles as data (config/styles.toml). No GL.
add_library(hl_style STATIC style_file.cpp)
hatchlight_layer(hl_style)
target_link_libraries(hl_style PUBLIC hl_tam hl_scene hl_control PRIVATE hl_toml)

# The look's GL passes: tonal art map textures, hatching, outlines, glow.
add_library(hl_npr STATIC tam_textures.cpp hatching_pass.cpp hatch_ink_cache.cpp outline_pass.cpp
                          glow_pass.cpp environment_backdrop.cpp)
hatchlight_layer(hl_npr)
target_link_libraries(hl_npr PUBLIC hl_tam hl_style hl_view hl_gl hl_scene)
