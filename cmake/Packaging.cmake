# Debian packages via CPack: `cpack -G DEB` in the build folder makes
#   hatchlight-renderer_<version>_<arch>.deb  (hatchlight, scenes, renderer config, units, and
#     the image codecs module hatchlight-image-codecs.so: OpenCV imgcodecs, loaded on first use)
#   hatchlight-inputd_<version>_<arch>.deb    (hatchlight-inputd, mapping, sim timelines, unit,
#     udev rules, and the file camera plugin hatchlight-camera-file.so: OpenCV videoio, loaded
#     when a camera source or mixed-reality plate is a recording)
#   hatchlight-camera-libcamera_<version>_<arch>.deb  (the libcamera camera plugin, where built:
#     the only package that depends on libcamera; the daemon recommends it, the renderer
#     suggests it, so neither is pinned to one libcamera ABI: cmake/CameraPluginPackage.cmake)
# Build `hatchlight hatchlight-inputd hatchlight-man hatchlight-camera-libcamera` first (cpack's
# install step builds nothing: CMAKE_SKIP_INSTALL_ALL_DEPENDENCY; the programs' own modules are
# built with them). The modules are installed beside the libcamera plugin
# (HATCHLIGHT_CAMERA_PLUGIN_RELATIVE_DIR) by their own folders' lists; dpkg-shlibdeps scans them
# with the programs, so each package still depends on the OpenCV modules it loads.
# Each package has its maintainer scripts (deploy/debian/{postinst,prerm,postrm}.in, filled in
# per package below): the shared `hatchlight` user and group, its units enabled and started
# as debhelper would, purge removes what the package made. Conffiles: deploy/debian/*/conffiles.
# Each ships copyright, changelog.Debian.gz and its lintian overrides; deploy/install-test.sh
# checks the lot in a clean Debian 12 root, lintian included.
include(GNUInstallDirs)
include(ManPages)
# `cpack` / `make install` need only the installed targets built, not the whole test suite.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

# The packages' version: HATCHLIGHT_PACKAGE_VERSION-HATCHLIGHT_PACKAGE_RELEASE (the Debian
# revision). The install test sets a lower HATCHLIGHT_PACKAGE_VERSION to build the "older"
# packages it upgrades from; the programs' --version stays the project's version.
set(HATCHLIGHT_PACKAGE_VERSION ${PROJECT_VERSION} CACHE STRING
    "Upstream part of the .deb packages' version (default: the project's version)")
set(HATCHLIGHT_PACKAGE_RELEASE 1 CACHE STRING "Debian revision of the .deb packages")
set(hatchlight_maintainer "Hatchlight <kiosk@hatchlight.invalid>")

install(TARGETS hatchlight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT renderer)
install(FILES config/hatchlight.toml DESTINATION /etc/hatchlight COMPONENT renderer)
install(DIRECTORY config/scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/hatchlight COMPONENT renderer)
# The environment probes the scenes name (../probes/ from scenes/).
install(DIRECTORY config/probes DESTINATION ${CMAKE_INSTALL_DATADIR}/hatchlight COMPONENT renderer)
install(FILES config/styles.toml DESTINATION ${CMAKE_INSTALL_DATADIR}/hatchlight COMPONENT renderer)
install(FILES deploy/systemd/hatchlight.service deploy/systemd/hatchlight-bench.service
        DESTINATION lib/systemd/system COMPONENT renderer)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT renderer)

install(TARGETS hatchlight-inputd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT daemon)
install(FILES config/inputd.toml DESTINATION /etc/hatchlight COMPONENT daemon)
install(DIRECTORY config/sim DESTINATION ${CMAKE_INSTALL_DATADIR}/hatchlight COMPONENT daemon)
install(FILES deploy/systemd/hatchlight-inputd.service DESTINATION lib/systemd/system
        COMPONENT daemon)
install(DIRECTORY deploy/udev/ DESTINATION lib/udev/rules.d COMPONENT daemon
        FILES_MATCHING PATTERN "*.rules")

# changelog.Debian.gz, made at configure time (dated by SOURCE_DATE_EPOCH when set).
string(TIMESTAMP HL_CHANGELOG_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
set(HL_PACKAGE_FULL_VERSION ${HATCHLIGHT_PACKAGE_VERSION}-${HATCHLIGHT_PACKAGE_RELEASE})
set(HL_MAINTAINER ${hatchlight_maintainer})
configure_file(deploy/debian/changelog.in ${PROJECT_BINARY_DIR}/debian/changelog.Debian @ONLY)
execute_process(COMMAND ${HATCHLIGHT_GZIP} -9n -c ${PROJECT_BINARY_DIR}/debian/changelog.Debian
                OUTPUT_FILE ${PROJECT_BINARY_DIR}/debian/changelog.Debian.gz
                COMMAND_ERROR_IS_FATAL ANY)

# hatchlight_package(COMPONENT PACKAGE ... OTHER_PACKAGE ... PROGRAM ... SUMMARY ...
#                    DESCRIPTION ... (plain lines, an empty one between paragraphs) DEPENDS ...
#                    ENABLE_UNITS ... START_UNITS ... [PURGE_DIRS ...]):
# the package's maintainer scripts (from the templates), control fields, copyright,
# changelog, lintian overrides and the program's bash completion.
#   ENABLE_UNITS  units with an [Install] section (deb-systemd-helper enable, purge)
#   START_UNITS   started on install, restarted on upgrade, stopped on removal
#   PURGE_DIRS    what the package's programs create at run time, removed on purge
function(hatchlight_package component)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "PACKAGE;OTHER_PACKAGE;SUMMARY;DESCRIPTION;DEPENDS;RECOMMENDS;SUGGESTS;PROGRAM"
                        "ENABLE_UNITS;START_UNITS;PURGE_DIRS")
  string(TOUPPER ${component} upper)
  set(HL_PACKAGE ${arg_PACKAGE})
  set(HL_OTHER_PACKAGE ${arg_OTHER_PACKAGE})
  list(JOIN arg_ENABLE_UNITS " " HL_ENABLE_UNITS)
  list(JOIN arg_START_UNITS " " HL_START_UNITS)
  list(JOIN arg_PURGE_DIRS " " HL_PURGE_DIRS)
  set(control ${PROJECT_BINARY_DIR}/debian/${component})
  foreach(script postinst prerm postrm)
    configure_file(${PROJECT_SOURCE_DIR}/deploy/debian/${script}.in ${control}/${script} @ONLY
                   FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
                                    GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  endforeach()
  set(CPACK_DEBIAN_${upper}_PACKAGE_NAME ${arg_PACKAGE} PARENT_SCOPE)
  set(CPACK_DEBIAN_${upper}_PACKAGE_DEPENDS ${arg_DEPENDS} PARENT_SCOPE)
  set(CPACK_DEBIAN_${upper}_PACKAGE_RECOMMENDS "${arg_RECOMMENDS}" PARENT_SCOPE)
  set(CPACK_DEBIAN_${upper}_PACKAGE_SUGGESTS "${arg_SUGGESTS}" PARENT_SCOPE)
  set(CPACK_DEBIAN_${upper}_DESCRIPTION "${arg_SUMMARY}\n${arg_DESCRIPTION}" PARENT_SCOPE)
  set(CPACK_DEBIAN_${upper}_PACKAGE_CONTROL_EXTRA ${control}/postinst ${control}/prerm
      ${control}/postrm ${PROJECT_SOURCE_DIR}/deploy/debian/${component}/conffiles PARENT_SCOPE)

  set(doc ${CMAKE_INSTALL_DATADIR}/doc/${arg_PACKAGE})
  install(FILES deploy/debian/copyright ${PROJECT_BINARY_DIR}/debian/changelog.Debian.gz
          DESTINATION ${doc} COMPONENT ${component})
  install(FILES deploy/debian/${component}/lintian-overrides
          DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides RENAME ${arg_PACKAGE}
          COMPONENT ${component})
  install(FILES deploy/bash-completion/hatchlight
          DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME ${arg_PROGRAM}
          COMPONENT ${component})
endfunction()

# What both packages' units need: adduser (the shared user), udev (the groups the units name,
# video, render and input, and our rules) and procps (/bin/kill, the units' ExecReload); a
# minimal Debian root has neither of the last two, and the units fail to start or reload
# without them (tests/install/service_test.sh).
set(hatchlight_unit_depends "adduser, udev, procps")
hatchlight_package(renderer
  PACKAGE hatchlight-renderer OTHER_PACKAGE hatchlight-inputd PROGRAM hatchlight
  SUMMARY "Real-time pen-and-ink shadows for museum exhibits"
  DESCRIPTION "The Hatchlight renderer draws a scene in pen and ink (hatching, outlines)\nwith real-time shadows, fullscreen on a kiosk's display through DRM/KMS, and\nfollows the light and technique set on its control socket. Offscreen, it\nrenders frames and the exact reference visibility, and benchmarks the shadow\ntechniques.\n\nThis package holds the hatchlight program, its scenes and settings, and the\nkiosk's systemd units."
  DEPENDS "${hatchlight_unit_depends}, libgl1-mesa-dri, libegl-mesa0"
  # hatchlight-inputd ships the file camera plugin, which a mixed-reality plate from a
  # recording loads.
  SUGGESTS "${HATCHLIGHT_CAMERA_PLUGIN_PACKAGE}, hatchlight-inputd"
  ENABLE_UNITS hatchlight.service hatchlight-bench.service
  START_UNITS hatchlight.service
  PURGE_DIRS /var/cache/hatchlight)
hatchlight_package(daemon
  PACKAGE hatchlight-inputd OTHER_PACKAGE hatchlight-renderer PROGRAM hatchlight-inputd
  SUMMARY "Input daemon for Hatchlight exhibits: knobs, HID dials, camera"
  DESCRIPTION "hatchlight-inputd turns rotary encoders on GPIO lines, HID dials and pads,\nkernel input devices, a camera following a visitor's flashlight, or a sim\ntimeline into control messages for the Hatchlight renderer.\n\nThis package holds the daemon, its mapping, sim timelines, systemd unit and\nudev rules."
  DEPENDS "${hatchlight_unit_depends}"
  RECOMMENDS ${HATCHLIGHT_CAMERA_PLUGIN_PACKAGE}
  ENABLE_UNITS hatchlight-inputd.service
  START_UNITS hatchlight-inputd.service)

# The camera plugin: a module, no program, unit or maintainer script; its Depends (libcamera)
# from shlibdeps, like the others'.
if(TARGET hatchlight-camera-libcamera)
  hatchlight_camera_plugin_component(${PROJECT_BINARY_DIR}/debian/changelog.Debian.gz)
  set(hatchlight_components renderer daemon camera_libcamera)
else()
  set(hatchlight_components renderer daemon)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME hatchlight)
set(CPACK_PACKAGE_VENDOR "Hatchlight")
set(CPACK_PACKAGE_CONTACT ${hatchlight_maintainer})
set(CPACK_PACKAGE_VERSION ${HATCHLIGHT_PACKAGE_VERSION})
set(CPACK_DEBIAN_PACKAGE_RELEASE ${HATCHLIGHT_PACKAGE_RELEASE})
# No CPACK_PACKAGE_DESCRIPTION_SUMMARY: CPack would put it before each package's own synopsis.
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL ${hatchlight_components})
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SOURCE hatchlight)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)
include(CPack)
