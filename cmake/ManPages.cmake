# The packages' man pages, gzip -9n into build/man/ as part of `all` (target hatchlight-man):
#   hatchlight(1), hatchlight-inputd(8)  help2man from the programs' --help and --version, with
#                                        the hand-written sections of docs/man/PROGRAM.h2m and a
#                                        section per subcommand (docs/man/make-manpage.sh)
#   hatchlight.toml(5), inputd.toml(5)   hand-written roff, docs/man/*.5
# and their install rules (renderer: hatchlight.1, hatchlight.toml.5; daemon: the others).
# A cross build runs the programs through CMAKE_CROSSCOMPILING_EMULATOR (qemu-aarch64-static);
# without help2man, or cross-compiling without an emulator, the two program pages are left out
# with a message (the install test and lintian then name what is missing).
# HATCHLIGHT_MAN_PAGES=OFF (the asan preset) makes and installs none: a sanitizer build is not
# packaged, and help2man would run its instrumented programs (LeakSanitizer at their exit).
option(HATCHLIGHT_MAN_PAGES "Make the man pages (part of all) and install them" ON)
find_program(HATCHLIGHT_HELP2MAN help2man)
find_program(HATCHLIGHT_GZIP gzip REQUIRED)
set(HATCHLIGHT_MAN_DIR ${PROJECT_BINARY_DIR}/man)
file(MAKE_DIRECTORY ${HATCHLIGHT_MAN_DIR})
set(_man_pages)

# hatchlight_man_page(PAGE SECTION COMPONENT [PROGRAM TARGET]): build/man/PAGE.SECTION.gz,
# installed into share/man/manSECTION of COMPONENT; from help2man when PROGRAM is given,
# else from docs/man/PAGE.SECTION.
function(hatchlight_man_page page section component)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "PROGRAM" "")
  if(NOT HATCHLIGHT_MAN_PAGES)
    return()
  endif()
  set(out ${HATCHLIGHT_MAN_DIR}/${page}.${section}.gz)
  set(src ${PROJECT_SOURCE_DIR}/docs/man)
  if(arg_PROGRAM)
    if(NOT HATCHLIGHT_HELP2MAN)
      message(WARNING "help2man not found (deploy/bootstrap.sh installs it): no ${page}(${section}) man page")
      return()
    endif()
    if(CMAKE_CROSSCOMPILING AND NOT CMAKE_CROSSCOMPILING_EMULATOR)
      message(STATUS "Cross-compiling without an emulator: ${page} can't run, no ${page}(${section}) man page")
      return()
    endif()
    add_custom_command(OUTPUT ${out}
      COMMAND ${src}/make-manpage.sh $<TARGET_FILE:${arg_PROGRAM}> ${section} ${src}/${page}.h2m ${out}
              ${CMAKE_CROSSCOMPILING_EMULATOR}
      DEPENDS ${arg_PROGRAM} ${src}/${page}.h2m ${src}/make-manpage.sh
      COMMENT "Man page ${page}(${section}) (help2man)"
      VERBATIM)
  else()
    set(plain ${HATCHLIGHT_MAN_DIR}/${page}.${section})
    add_custom_command(OUTPUT ${out}
      COMMAND ${CMAKE_COMMAND} -E copy ${src}/${page}.${section} ${plain}
      COMMAND ${HATCHLIGHT_GZIP} -9nf ${plain}
      DEPENDS ${src}/${page}.${section}
      COMMENT "Man page ${page}(${section})"
      VERBATIM)
  endif()
  install(FILES ${out} DESTINATION ${CMAKE_INSTALL_MANDIR}/man${section} COMPONENT ${component})
  set(_man_pages ${_man_pages} ${out} PARENT_SCOPE)
endfunction()

hatchlight_man_page(hatchlight 1 renderer PROGRAM hatchlight)
hatchlight_man_page(hatchlight.toml 5 renderer)
hatchlight_man_page(hatchlight-inputd 8 daemon PROGRAM hatchlight-inputd)
hatchlight_man_page(inputd.toml 5 daemon)
add_custom_target(hatchlight-man ALL DEPENDS ${_man_pages})
