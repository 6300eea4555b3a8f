# Camera input. Needs OpenCV core, imgproc and videoio; the libcamera backend only where
# libcamera was found.

# hl_frame_sources: where camera frames come from (synthetic, video file / image sequence,
# libcamera), their checks and pacing. Both programs link it: the daemon's flashlight tracker
# and the renderer's mixed-reality plate feed (render/kiosk/plate_feed).
add_library(hl_frame_sources STATIC
  camera_geometry.cpp
  frame_check.cpp
  plane_copy.cpp
  feed_watchdog.cpp
  synthetic_scene.cpp
  frame_pacer.cpp
  synthetic_source.cpp
  video_file_source.cpp)
hatchlight_layer(hl_frame_sources)
target_link_libraries(hl_frame_sources
  PUBLIC hl_util hatchlight::opencv_core hatchlight::opencv_imgproc hatchlight::opencv_videoio)
if(HATCHLIGHT_HAVE_LIBCAMERA)
  target_sources(hl_frame_sources PRIVATE libcamera_source.cpp)
  target_link_libraries(hl_frame_sources PRIVATE PkgConfig::LIBCAMERA)
  target_compile_definitions(hl_frame_sources PUBLIC HATCHLIGHT_HAVE_LIBCAMERA=1)
endif()

# hl_camera: the daemon's camera: the [camera] config, the flashlight tracker and the light
# inputs it feeds the mapping. The tracker, geometry and config are pure and test without any
# device.
add_library(hl_camera STATIC camera_config.cpp light_inputs.cpp flashlight_tracker.cpp
                             open_frame_source.cpp)
hatchlight_layer(hl_camera)
target_link_libraries(hl_camera PUBLIC hl_frame_sources hl_control hl_mapping PRIVATE hl_toml)
