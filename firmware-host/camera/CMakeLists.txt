# Camera input: frame sources (synthetic, video file / image sequence, libcamera), the
# flashlight tracker, camera geometry and the [camera] config. Needs OpenCV core, imgproc
# and videoio; the libcamera backend only where libcamera was found. The tracker, geometry and
# config are pure and test without any device.
add_library(hl_camera STATIC
  camera_geometry.cpp
  camera_config.cpp
  frame_check.cpp
  plane_copy.cpp
  feed_watchdog.cpp
  light_inputs.cpp
  flashlight_tracker.cpp
  synthetic_scene.cpp
  frame_pacer.cpp
  synthetic_source.cpp
  video_file_source.cpp
  open_frame_source.cpp)
target_include_directories(hl_camera PUBLIC ${PROJECT_SOURCE_DIR}/firmware-host)
target_link_libraries(hl_camera
  PUBLIC hl_control hl_mapping hatchlight::opencv_core hatchlight::opencv_imgproc hatchlight::opencv_videoio
  PRIVATE hl_toml)

if(HATCHLIGHT_HAVE_LIBCAMERA)
  target_sources(hl_camera PRIVATE libcamera_source.cpp)
  target_link_libraries(hl_camera PRIVATE PkgConfig::LIBCAMERA)
  target_compile_definitions(hl_camera PUBLIC HATCHLIGHT_HAVE_LIBCAMERA=1)
endif()
