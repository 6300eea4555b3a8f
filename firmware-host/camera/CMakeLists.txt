# Camera input. Needs OpenCV core, imgproc and videoio. Neither libcamera nor videoio is linked
# into the programs: their frame sources are plugins that hl_frame_sources loads at run time,
# the libcamera one (libcamera_plugin/, built where libcamera was found) and the file one
# (file_plugin/: videoio maps ffmpeg, GStreamer and GDAL, some 40 MB resident, which a daemon
# that plays no recording must not carry).

# hl_frame_sources: where camera frames come from (synthetic, the camera plugins: libcamera and
# video file / image sequence), their checks and pacing. Both programs link it: the daemon's
# flashlight tracker and the renderer's mixed-reality plate feed (render/kiosk/plate_feed).
add_library(hl_frame_sources STATIC
  camera_geometry.cpp
  camera_plugin.cpp
  frame_check.cpp
  plane_rows.cpp
  feed_watchdog.cpp
  synthetic_scene.cpp
  frame_pacer.cpp
  synthetic_source.cpp)
hatchlight_layer(hl_frame_sources)
target_link_libraries(hl_frame_sources
  PUBLIC hl_util hatchlight::opencv_core hatchlight::opencv_imgproc
  PRIVATE ${CMAKE_DL_LIBS})
# Where the plugins are looked for (cmake/CameraPluginPackage.cmake; $HATCHLIGHT_CAMERA_PLUGIN
# and $HATCHLIGHT_CAMERA_FILE_PLUGIN override it at run time).
set_source_files_properties(camera_plugin.cpp PROPERTIES
  COMPILE_DEFINITIONS HATCHLIGHT_CAMERA_PLUGIN_DIR="${HATCHLIGHT_CAMERA_PLUGIN_DIR}")
add_subdirectory(file_plugin)
if(HATCHLIGHT_HAVE_LIBCAMERA)
  add_subdirectory(libcamera_plugin)
endif()

# hl_camera: the daemon's camera: the [camera] config, the flashlight tracker and the light
# inputs it feeds the mapping. The tracker, geometry and config are pure and test without any
# device.
add_library(hl_camera STATIC camera_config.cpp light_inputs.cpp flashlight_tracker.cpp
                             open_frame_source.cpp)
hatchlight_layer(hl_camera)
target_link_libraries(hl_camera PUBLIC hl_frame_sources hl_control hl_mapping PRIVATE hl_toml)
