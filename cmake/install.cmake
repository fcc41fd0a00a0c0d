# Installing balancelab on lab PCs (issue 16): `cmake --install BUILD --prefix P` and a Debian
# package (`cpack -G DEB`, scripts/package.sh). Layout under P:
#   bin/balancelab
#   share/balancelab/protocols/*.toml    the bundled protocols (protocols/library)
#   share/balancelab/scripts/*.csv       the example input scripts (data/scripts)
#   share/doc/balancelab/                the manual (README.md, docs/, protocols/README.md)
#   share/man/man1/balancelab*.1         man pages, generated from --help (dist/make_man_pages.sh)
#   share/bash-completion/completions/balancelab
# The installed program finds share/balancelab beside itself (app/resource_paths.h), so the
# same files work under any prefix, and a copy moved to another prefix still works.
include(GNUInstallDirs)

install(TARGETS balancelab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/protocols/library/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/balancelab/protocols FILES_MATCHING PATTERN "*.toml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/scripts/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/balancelab/scripts)
# The manual keeps the source tree's layout, so its relative links resolve where it is installed.
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png" PATTERN "*.svg")
install(FILES ${PROJECT_SOURCE_DIR}/protocols/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/protocols)
# protocols/README.md links to library/: in the installed manual that is a relative symbolic
# link to the installed protocols (one copy of them, as Debian packages link docs to data).
file(RELATIVE_PATH balance_protocols_from_doc /${CMAKE_INSTALL_DOCDIR}/protocols
     /${CMAKE_INSTALL_DATADIR}/balancelab/protocols)
install(CODE "file(CREATE_LINK ${balance_protocols_from_doc}
  \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}/protocols/library\" SYMBOLIC)")
install(FILES ${PROJECT_SOURCE_DIR}/dist/balancelab.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME balancelab)

# Man pages: help2man reads the built program's --help after every link, so they cannot drift.
find_program(BALANCE_HELP2MAN help2man)
if(NOT BALANCE_HELP2MAN)
  message(FATAL_ERROR "help2man not found: the man pages are generated with it. Install the Debian "
                      "package help2man (scripts/deps.sh installs everything balancelab needs).")
endif()
set(BALANCE_MAN_DIR ${PROJECT_BINARY_DIR}/man/man1)
add_custom_command(
  OUTPUT ${PROJECT_BINARY_DIR}/man/man-pages.stamp
  # The sanitizer build's program reads --help like any other; a leak report at exit would only
  # fail the build here (the test suite checks leaks).
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
          bash ${PROJECT_SOURCE_DIR}/dist/make_man_pages.sh $<TARGET_FILE:balancelab> ${BALANCE_MAN_DIR}
          ${PROJECT_VERSION}
  COMMAND ${CMAKE_COMMAND} -E touch ${PROJECT_BINARY_DIR}/man/man-pages.stamp
  DEPENDS balancelab ${PROJECT_SOURCE_DIR}/dist/make_man_pages.sh
  COMMENT "Man pages from balancelab --help (help2man)"
  VERBATIM)
add_custom_target(balancelab_man_pages ALL DEPENDS ${PROJECT_BINARY_DIR}/man/man-pages.stamp)
install(DIRECTORY ${BALANCE_MAN_DIR}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# The Debian package (CPack's DEB generator; docs/development.md says why not a debian/ folder).
set(CPACK_PACKAGE_NAME balancelab)
set(CPACK_PACKAGE_VENDOR "balancelab")
set(CPACK_PACKAGE_CONTACT "balancelab maintainers <balancelab@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "human balancing experiments with imposed feedback delays")
string(CONCAT CPACK_DEBIAN_PACKAGE_DESCRIPTION  # after the summary line, which CPack prepends
       "A subject keeps a ball on a see-saw, a pendulum-cart on a see-saw, a stick on a cart or a\n"
       "reaction-wheel pendulum upright through a joystick or a mouse, while balancelab imposes a\n"
       "visual feedback delay, logs every sample into a SQLite database and compares what the\n"
       "subject achieves with the stability theory of the delayed system.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)  # as Debian ships binaries; debugging is for the build tree
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # balancelab_VERSION_ARCH.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Depends: every shared library the program links, with its Debian package and minimum version
# (dpkg-shlibdeps), and what it opens at run time that no linker sees.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(BALANCE_BUILD_UI)
  # ui/font_atlas.h reads DejaVu Sans; SDL opens libGL with dlopen for the window.
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, libgl1")
endif()
# render --video runs the ffmpeg program (app/cmd_render.cpp); without it only that option fails.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "bash-completion, man-db")
set(CPACK_GENERATOR DEB)
include(CPack)
