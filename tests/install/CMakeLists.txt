# The .deb packages installed into a clean Debian 12 root (debootstrap + chroot) and the
# installed renderer run there. Needs root and the Debian mirror; skips otherwise.
add_test(NAME install_deb_in_clean_debian12
         COMMAND ${PROJECT_SOURCE_DIR}/deploy/install-test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install_deb_in_clean_debian12 PROPERTIES
  LABELS install
  SKIP_RETURN_CODE 77
  RUN_SERIAL TRUE
  TIMEOUT 1800)

# The shipped units under systemd (booted in the clean root) with all their hardening: score,
# start, journal priorities, reload, end to end, crash and watchdog. Uses the .debs above.
add_test(NAME service_units_hardened
         COMMAND ${PROJECT_SOURCE_DIR}/tests/install/service_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(service_units_hardened PROPERTIES
  LABELS install
  SKIP_RETURN_CODE 77
  RUN_SERIAL TRUE
  FIXTURES_REQUIRED hatchlight_debs
  TIMEOUT 900)
set_tests_properties(install_deb_in_clean_debian12 PROPERTIES FIXTURES_SETUP hatchlight_debs)

# The bash completion against the built programs (the install test runs it again against
# the installed ones).
add_test(NAME install_bash_completion
         COMMAND ${PROJECT_SOURCE_DIR}/tests/install/completion_test.sh
                 ${PROJECT_SOURCE_DIR}/deploy/bash-completion/hatchlight
                 $<TARGET_FILE_DIR:hatchlight> $<TARGET_FILE_DIR:hatchlight-inputd>)
set_tests_properties(install_bash_completion PROPERTIES LABELS install)

# The man pages render without roff warnings (built by target hatchlight-man into build/man,
# cmake/ManPages.cmake's HATCHLIGHT_MAN_DIR, which is set only after tests/ is read).
add_test(NAME install_man_pages
         COMMAND ${PROJECT_SOURCE_DIR}/tests/install/man_pages_test.sh ${PROJECT_BINARY_DIR}/man)
set_tests_properties(install_man_pages PROPERTIES LABELS install)

# A package build refuses to drop a kiosk backend silently (HATCHLIGHT_REQUIRE_ALL_FEATURES).
add_test(NAME install_require_all_features
         COMMAND ${PROJECT_SOURCE_DIR}/tests/install/require_all_features_test.sh
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(install_require_all_features PROPERTIES LABELS install TIMEOUT 300)
