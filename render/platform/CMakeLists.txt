# EGL display paths: kms (DRM/KMS + GBM), surfaceless, device. Knows no scene, technique or style.
add_library(hl_platform STATIC egl_context.cpp display_loss.cpp surfaceless_platform.cpp
                               device_platform.cpp open_platform.cpp)
hatchlight_layer(hl_platform)
target_link_libraries(hl_platform PUBLIC hl_gl PkgConfig::EGL PRIVATE spdlog::spdlog)
if(HATCHLIGHT_HAVE_GBM AND HATCHLIGHT_HAVE_DRM)
  target_sources(hl_platform PRIVATE kms_platform.cpp)
  target_compile_definitions(hl_platform PRIVATE HATCHLIGHT_HAVE_KMS)
  target_link_libraries(hl_platform PRIVATE PkgConfig::GBM PkgConfig::DRM)
endif()
