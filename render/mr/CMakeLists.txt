# Mixed reality: real-shadow detection (pure, OpenCV core + imgproc) and the mr-detect command
# (image files through the image codecs module, render/image/codecs_module: imgcodecs loaded on
# first use). Built only where those OpenCV modules were found.
add_library(hl_mr STATIC shadow_detection.cpp shadow_metrics.cpp)
hatchlight_layer(hl_mr)
target_link_libraries(hl_mr PUBLIC hatchlight::opencv_core hatchlight::opencv_imgproc)

add_library(hl_mr_command STATIC mr_detect_command.cpp)
target_link_libraries(hl_mr_command
  PUBLIC hl_mr CLI11::CLI11
  PRIVATE hl_image nlohmann_json::nlohmann_json)

# Mixed reality per camera frame: the real geometry's shadow estimate (the reference ray
# caster), its refinement (hl_mr) and ρ per material, as a plate for the renderer.
add_library(hl_mr_plate STATIC plate_compositor.cpp)
target_link_libraries(hl_mr_plate PUBLIC hl_mr hl_reference hatchlight::opencv_core hatchlight::opencv_imgproc)
