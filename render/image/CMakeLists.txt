# PNG and PFM files, written atomically (no temporary file left by SIGINT/SIGTERM); images
# decoded into linear light (PNG through libpng; Radiance .hdr through the image codecs module,
# OpenCV imgcodecs loaded on first use, where the build has imgcodecs, else a clear error).
add_library(hl_image STATIC image_files.cpp temporary_files.cpp png_decode.cpp
                            radiance_header.cpp)
hatchlight_layer(hl_image)
target_link_libraries(hl_image PRIVATE PNG::PNG)
if(HATCHLIGHT_HAVE_OPENCV_CORE AND HATCHLIGHT_HAVE_OPENCV_IMGCODECS)
  # The loader is linked; imgcodecs only by the module (codecs_module/).
  target_sources(hl_image PRIVATE image_codecs.cpp radiance_decode_codecs.cpp)
  target_link_libraries(hl_image PRIVATE ${CMAKE_DL_LIBS})
  set_source_files_properties(image_codecs.cpp PROPERTIES
    COMPILE_DEFINITIONS HATCHLIGHT_MODULE_DIR="${HATCHLIGHT_CAMERA_PLUGIN_DIR}")
  add_subdirectory(codecs_module)
else()
  target_sources(hl_image PRIVATE radiance_decode_absent.cpp)
endif()
