# EGL display paths: kms (DRM/KMS + GBM), surfaceless, device. Knows no scene, technique or style.
# hl_display_logic: the pure part (connector and mode choice, rotation and mirror), no GL or DRM,
# so the settings file and the unit tests use it without a display.
add_library(hl_display_logic STATIC display_transform.cpp display_choice.cpp)
hatchlight_layer(hl_display_logic)
target_link_libraries(hl_display_logic PRIVATE spdlog::spdlog)

add_library(hl_platform STATIC egl_context.cpp display_loss.cpp display_transform_pass.cpp
                               surfaceless_platform.cpp device_platform.cpp open_platform.cpp)
hatchlight_layer(hl_platform)
target_link_libraries(hl_platform PUBLIC hl_gl hl_display_logic PkgConfig::EGL
                      PRIVATE spdlog::spdlog)
if(HATCHLIGHT_HAVE_GBM AND HATCHLIGHT_HAVE_DRM)
  target_sources(hl_platform PRIVATE kms_platform.cpp)
  target_compile_definitions(hl_platform PRIVATE HATCHLIGHT_HAVE_KMS)
  target_link_libraries(hl_platform PRIVATE PkgConfig::GBM PkgConfig::DRM)
endif()
