# PNG and PFM files, written atomically (no temporary file left by SIGINT/SIGTERM); images
# decoded into linear light (PNG through libpng; Radiance .hdr through OpenCV imgcodecs where
# the build has it, else a clear error).
add_library(hl_image STATIC image_files.cpp temporary_files.cpp png_decode.cpp
                            radiance_header.cpp)
hatchlight_layer(hl_image)
target_link_libraries(hl_image PRIVATE PNG::PNG)
if(HATCHLIGHT_HAVE_OPENCV_CORE AND HATCHLIGHT_HAVE_OPENCV_IMGCODECS)
  target_sources(hl_image PRIVATE radiance_decode_opencv.cpp)
  target_link_libraries(hl_image PRIVATE hatchlight::opencv_imgcodecs hatchlight::opencv_core)
else()
  target_sources(hl_image PRIVATE radiance_decode_absent.cpp)
endif()
