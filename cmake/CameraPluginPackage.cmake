# The camera plugin's place and package, in one file for both builds that make it: the
# project's package build (cmake/Packaging.cmake, beside hatchlight-renderer and
# hatchlight-inputd) and the plugin's own project (firmware-host/camera/libcamera_plugin, what
# deploy/build-camera-plugin.sh configures on a Raspberry Pi OS board).

set(hatchlight_camera_plugin_source_root ${CMAKE_CURRENT_LIST_DIR}/..)

# Where the module lives: /usr/lib/<multiarch>/hatchlight/, the programs' default
# (HATCHLIGHT_CAMERA_PLUGIN_DIR, compiled into hl_frame_sources).
if(CMAKE_LIBRARY_ARCHITECTURE)
  set(HATCHLIGHT_CAMERA_PLUGIN_RELATIVE_DIR lib/${CMAKE_LIBRARY_ARCHITECTURE}/hatchlight)
else()
  set(HATCHLIGHT_CAMERA_PLUGIN_RELATIVE_DIR lib/hatchlight)
endif()
set(HATCHLIGHT_CAMERA_PLUGIN_DIR /usr/${HATCHLIGHT_CAMERA_PLUGIN_RELATIVE_DIR})
# The other modules the programs dlopen live there too: the file camera plugin
# (hatchlight-camera-file.so, package hatchlight-inputd) and the image codecs
# (hatchlight-image-codecs.so, package hatchlight-renderer). The build tree makes them in one
# folder, where the tests' environment points the programs (cmake/HatchlightTesting.cmake).
set(HATCHLIGHT_MODULE_BUILD_DIR ${CMAKE_BINARY_DIR}/modules)

set(HATCHLIGHT_CAMERA_PLUGIN_PACKAGE hatchlight-camera-libcamera)
set(HATCHLIGHT_CAMERA_PLUGIN_SUMMARY "libcamera frame source for Hatchlight's camera")
set(HATCHLIGHT_CAMERA_PLUGIN_DESCRIPTION
    "The camera plugin that hatchlight-inputd (flashlight tracking) and hatchlight\n(mixed-reality plate) load at run time for a libcamera camera. Without it\nthe camera is reported absent and everything else runs. Built against one\nlibcamera ABI; on Raspberry Pi OS rebuild it against the board's own\nlibcamera with deploy/build-camera-plugin.sh.")
# The IPA modules (a Raspberry Pi camera's tuning) are a package of their own in Debian; a USB
# camera needs none, so they are recommended, not required. libcamera itself comes from
# shlibdeps (libcamera0.0.3 on Debian 12, libcamera0.N on Raspberry Pi OS).
set(HATCHLIGHT_CAMERA_PLUGIN_RECOMMENDS "libcamera-ipa")

# The package's copyright, `changelog_gz` (its build's changelog.Debian.gz), lintian overrides
# and control fields (component camera_libcamera): what both builds' packages hold alike.
macro(hatchlight_camera_plugin_component changelog_gz)
  install(FILES ${hatchlight_camera_plugin_source_root}/deploy/debian/copyright ${changelog_gz}
          DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${HATCHLIGHT_CAMERA_PLUGIN_PACKAGE}
          COMPONENT camera_libcamera)
  install(FILES ${hatchlight_camera_plugin_source_root}/deploy/debian/camera-libcamera/lintian-overrides
          DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides
          RENAME ${HATCHLIGHT_CAMERA_PLUGIN_PACKAGE} COMPONENT camera_libcamera)
  set(CPACK_DEBIAN_CAMERA_LIBCAMERA_PACKAGE_NAME ${HATCHLIGHT_CAMERA_PLUGIN_PACKAGE})
  set(CPACK_DEBIAN_CAMERA_LIBCAMERA_DESCRIPTION
      "${HATCHLIGHT_CAMERA_PLUGIN_SUMMARY}\n${HATCHLIGHT_CAMERA_PLUGIN_DESCRIPTION}")
  set(CPACK_DEBIAN_CAMERA_LIBCAMERA_PACKAGE_RECOMMENDS ${HATCHLIGHT_CAMERA_PLUGIN_RECOMMENDS})
endmacro()

# The plugin's own project packages the module alone: hatchlight-camera-libcamera_
# VERSION+libcameraX.Y.Z_ARCH.deb, which sorts above the Debian-built one of the same release,
# so `apt install ./that.deb` replaces it.
macro(hatchlight_camera_plugin_package_alone)
  set(HATCHLIGHT_PACKAGE_VERSION "0.0.0" CACHE STRING "Hatchlight release the plugin belongs to")
  set(HATCHLIGHT_PACKAGE_RELEASE 1 CACHE STRING "Debian revision")
  # A changelog entry that says what was built against what; the lintian overrides of the
  # project's package build.
  string(TIMESTAMP HL_CHANGELOG_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
  set(HL_PACKAGE_FULL_VERSION
      ${HATCHLIGHT_PACKAGE_VERSION}-${HATCHLIGHT_PACKAGE_RELEASE}+libcamera${LIBCAMERA_VERSION})
  set(HL_MAINTAINER "Hatchlight <kiosk@hatchlight.invalid>")
  set(changelog ${PROJECT_BINARY_DIR}/debian/changelog.Debian)
  configure_file(
    ${hatchlight_camera_plugin_source_root}/deploy/debian/camera-libcamera/changelog.in
    ${changelog} @ONLY)
  find_program(HATCHLIGHT_GZIP gzip REQUIRED)
  execute_process(COMMAND ${HATCHLIGHT_GZIP} -9n -c ${changelog} OUTPUT_FILE ${changelog}.gz
                  COMMAND_ERROR_IS_FATAL ANY)
  hatchlight_camera_plugin_component(${changelog}.gz)
  set(CPACK_GENERATOR DEB)
  set(CPACK_PACKAGE_NAME ${HATCHLIGHT_CAMERA_PLUGIN_PACKAGE})
  set(CPACK_PACKAGE_VENDOR "Hatchlight")
  set(CPACK_PACKAGE_CONTACT "Hatchlight <kiosk@hatchlight.invalid>")
  set(CPACK_PACKAGE_VERSION ${HATCHLIGHT_PACKAGE_VERSION})
  set(CPACK_DEBIAN_PACKAGE_RELEASE "${HATCHLIGHT_PACKAGE_RELEASE}+libcamera${LIBCAMERA_VERSION}")
  set(CPACK_DEB_COMPONENT_INSTALL ON)
  set(CPACK_COMPONENTS_ALL camera_libcamera)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SOURCE hatchlight)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_PACKAGE_SECTION misc)
  set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
  set(CPACK_STRIP_FILES ON)
  include(CPack)
endmacro()
