# Debian packages via CPack: `cpack -G DEB` in the build folder makes
#   hatchlight-renderer_<version>_<arch>.deb  (hatchlight, scenes, renderer config, unit)
#   hatchlight-inputd_<version>_<arch>.deb    (hatchlight-inputd, mapping, sim timelines, unit, udev rules)
# Both create the `hatchlight` system user and group on install (deploy/debian/postinst).
include(GNUInstallDirs)
# `cpack` / `make install` need only the installed targets built, not the whole test suite.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

install(TARGETS hatchlight RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT renderer)
install(FILES config/hatchlight.toml DESTINATION /etc/hatchlight COMPONENT renderer)
install(DIRECTORY config/scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/hatchlight COMPONENT renderer)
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

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME hatchlight)
set(CPACK_PACKAGE_VENDOR "Hatchlight")
set(CPACK_PACKAGE_CONTACT "Hatchlight <kiosk@hatchlight.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Real-time pen-and-ink shadows for museum exhibits")
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL renderer daemon)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_RENDERER_PACKAGE_NAME hatchlight-renderer)
set(CPACK_DEBIAN_DAEMON_PACKAGE_NAME hatchlight-inputd)
# udev: the groups the units name (video, render, input) and our rules; procps: /bin/kill,
# the units' ExecReload (a minimal Debian root has neither, and the units fail without them).
set(CPACK_DEBIAN_RENDERER_PACKAGE_DEPENDS "adduser, udev, procps, libgl1-mesa-dri, libegl-mesa0")
set(CPACK_DEBIAN_DAEMON_PACKAGE_DEPENDS "adduser, udev, procps")
set(CPACK_DEBIAN_RENDERER_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/deploy/debian/postinst
    ${PROJECT_SOURCE_DIR}/deploy/debian/renderer/conffiles)
set(CPACK_DEBIAN_DAEMON_PACKAGE_CONTROL_EXTRA ${PROJECT_SOURCE_DIR}/deploy/debian/postinst
    ${PROJECT_SOURCE_DIR}/deploy/debian/daemon/conffiles)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
