# hatchlight-image-codecs.so: OpenCV imgcodecs behind a small C ABI (image/image_codecs_abi.h):
# Radiance .hdr environment probes and `hatchlight mr-detect`'s photos. imgcodecs maps GDAL,
# poppler, OpenEXR, libavcodec's image formats and more at program start (some 40 MB resident in
# every process that links it), so the renderer loads this module on first use instead
# (image/image_codecs.h). Shipped in hatchlight-renderer.
add_library(hatchlight-image-codecs MODULE image_codecs_module.cpp)
# Only the entry is exported. In the build tree beside the other modules, where the tests point
# $HATCHLIGHT_IMAGE_CODECS_MODULE (cmake/HatchlightTesting.cmake).
set_target_properties(hatchlight-image-codecs PROPERTIES
  PREFIX "" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON UNITY_BUILD OFF
  LIBRARY_OUTPUT_DIRECTORY ${HATCHLIGHT_MODULE_BUILD_DIR})
target_include_directories(hatchlight-image-codecs PRIVATE ${CMAKE_BINARY_DIR}/layers/hl_image)
target_link_libraries(hatchlight-image-codecs PRIVATE hatchlight::opencv_imgcodecs
                                                      hatchlight::opencv_core)
target_link_options(hatchlight-image-codecs PRIVATE -Wl,--no-undefined)

# Beside the camera plugins (cmake/CameraPluginPackage.cmake), in the renderer's package.
install(TARGETS hatchlight-image-codecs
        LIBRARY DESTINATION ${HATCHLIGHT_CAMERA_PLUGIN_RELATIVE_DIR} COMPONENT renderer)
