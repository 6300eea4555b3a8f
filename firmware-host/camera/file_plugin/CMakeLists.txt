# hatchlight-camera-file.so: the camera's "file" source (a video file or an image sequence
# played as a camera) as a plugin (camera_plugin_abi.h's open_file) that the daemon's [camera]
# and the renderer's mixed-reality plate dlopen when their source is a file. It is the only
# code of the programs that links OpenCV videoio, whose codecs (ffmpeg, GStreamer, GDAL through
# imgcodecs) cost tens of MB of resident memory in any process that maps them. A core feature:
# built with the camera and shipped in hatchlight-inputd.
add_library(hatchlight-camera-file MODULE
  file_plugin.cpp
  video_file_source.cpp
  # The pacer and what it uses, compiled in (the programs' static libraries are not PIC).
  ../frame_pacer.cpp
  ${PROJECT_SOURCE_DIR}/render/control/util/unique_fd.cpp
  ${PROJECT_SOURCE_DIR}/render/control/util/monotonic_clock.cpp)
# Only the entry is exported; the module's C++ stays its own. In the build tree beside the other
# modules, where the tests point $HATCHLIGHT_CAMERA_FILE_PLUGIN (cmake/HatchlightTesting.cmake).
set_target_properties(hatchlight-camera-file PROPERTIES
  PREFIX "" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON UNITY_BUILD OFF
  LIBRARY_OUTPUT_DIRECTORY ${HATCHLIGHT_MODULE_BUILD_DIR})
target_include_directories(hatchlight-camera-file PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_BINARY_DIR}/layers/hl_frame_sources ${CMAKE_BINARY_DIR}/layers/hl_util)
target_link_libraries(hatchlight-camera-file PRIVATE hatchlight::opencv_videoio
                                                     hatchlight::opencv_core)
# Every symbol resolved at link time: a missing one is a build error here, not a dlopen failure.
target_link_options(hatchlight-camera-file PRIVATE -Wl,--no-undefined)

# Beside the libcamera plugin (cmake/CameraPluginPackage.cmake), in the daemon's package.
install(TARGETS hatchlight-camera-file
        LIBRARY DESTINATION ${HATCHLIGHT_CAMERA_PLUGIN_RELATIVE_DIR} COMPONENT daemon)
