# Installing and packaging (packaging/README.md): `cmake --install BUILD` puts the programs in
# bin/ and their data in share/ (the same tree under /usr from the .deb); `cpack -G DEB` in the
# build folder (scripts/package.sh) makes leggen_<version>_amd64.deb.
include(GNUInstallDirs)
# Sanitizer and fuzzing builds are for tests, not for installing: they make no man pages (a program run under
# LeakSanitizer at build time would fail the build on its libraries' leaks at exit).
set(leg_for_install TRUE)
if(NOT (LEG_SANITIZE STREQUAL "OFF" OR LEG_SANITIZE STREQUAL "") OR LEG_BUILD_FUZZERS)
  set(leg_for_install FALSE)
endif()

# The programs. leggen-cli is its own walk worker; leggen-render, the Qt part it runs for figures
# and videos, is a private program (libexec/leggen), found there by leggen-cli.
install(TARGETS leggen-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET leggen)
  install(TARGETS leggen RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(TARGETS leggen-render RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/leggen)
endif()

# The data, laid out as in the source tree so that the experiment sets' relative paths
# (../robots/…, ../resources/params/…) hold: share/leggen/{robots,resources/{params,worlds},experiments}.
set(LEG_DATA_DIR ${CMAKE_INSTALL_DATADIR}/leggen)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots/ DESTINATION ${LEG_DATA_DIR}/robots FILES_MATCHING PATTERN "*.json")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/params/ DESTINATION ${LEG_DATA_DIR}/resources/params
        FILES_MATCHING PATTERN "*.json")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/worlds/ DESTINATION ${LEG_DATA_DIR}/resources/worlds
        FILES_MATCHING PATTERN "*.json")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/experiments/ DESTINATION ${LEG_DATA_DIR}/experiments
        FILES_MATCHING PATTERN "*.json")
# The documentation (Help → Documentation finds it in share/doc/leggen).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/leggen
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png" PATTERN "results" EXCLUDE)

# The desktop: menu entry, AppStream metainfo, icon (SVG, and PNGs where rsvg-convert is found).
if(TARGET leggen)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/linux/io.github.leggen.Workbench.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/linux/io.github.leggen.Workbench.metainfo.xml
          DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/leggen.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  find_program(LEG_RSVG_CONVERT rsvg-convert)
  if(LEG_RSVG_CONVERT)
    foreach(size 16 32 48 64 128 256)
      set(png ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}/leggen.png)
      add_custom_command(OUTPUT ${png}
                         COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}
                         COMMAND ${LEG_RSVG_CONVERT} -w ${size} -h ${size} -o ${png}
                                 ${PROJECT_SOURCE_DIR}/resources/icons/leggen.svg
                         DEPENDS ${PROJECT_SOURCE_DIR}/resources/icons/leggen.svg VERBATIM)
      list(APPEND leg_icons ${png})
      install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
    endforeach()
    add_custom_target(leggen_icons ALL DEPENDS ${leg_icons})
  else()
    message(STATUS "rsvg-convert not found (apt-get install librsvg2-bin): the PNG icons are not made")
  endif()
endif()

# Man pages from the programs' own --help, made at build time (help2man).
find_program(LEG_HELP2MAN help2man)
if(LEG_HELP2MAN AND leg_for_install)
  set(leg_man_pages)
  foreach(program leggen-cli leggen)
    if(NOT TARGET ${program})
      continue()
    endif()
    set(page ${CMAKE_CURRENT_BINARY_DIR}/man/${program}.1)
    add_custom_command(OUTPUT ${page}.gz
                       COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/man
                       COMMAND ${CMAKE_COMMAND} -E env QT_QPA_PLATFORM=offscreen ${LEG_HELP2MAN} --no-info
                               --no-discard-stderr --section=1 --name=${PROJECT_DESCRIPTION} --output=${page}
                               $<TARGET_FILE:${program}>
                       COMMAND gzip -9nf ${page}
                       DEPENDS ${program} VERBATIM)
    list(APPEND leg_man_pages ${page}.gz)
    install(FILES ${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endforeach()
  add_custom_target(leggen_man_pages ALL DEPENDS ${leg_man_pages})
elseif(leg_for_install)
  message(STATUS "help2man not found (apt-get install help2man): the man pages are not made")
endif()

# The package's changelog (Debian's format, as a native package has it).
set(leg_changelog ${CMAKE_CURRENT_BINARY_DIR}/changelog.gz)
add_custom_command(OUTPUT ${leg_changelog}
                   COMMAND gzip -9nc ${CMAKE_CURRENT_SOURCE_DIR}/changelog > ${leg_changelog}
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/changelog)
add_custom_target(leggen_changelog ALL DEPENDS ${leg_changelog})
install(FILES ${leg_changelog} DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/leggen)
# What Debian's policy asks of every package: its copyright and licence (packaging/copyright).
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/leggen)
# What lintian is told to accept, each with its reason (packaging/lintian-overrides).
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/lintian-overrides DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides
        RENAME leggen)

# The Debian package.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME leggen)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "LegGen Workbench developers")
# The maintainer: set it for a package that is handed out (lintian flags the placeholder).
set(LEG_PACKAGE_CONTACT "LegGen Workbench developers <leggen@localhost>" CACHE STRING
    "The .deb's Maintainer field: Name <address>")
set(CPACK_PACKAGE_CONTACT "${LEG_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "evolves stable gaits for simulated legged robots")
set(CPACK_PACKAGE_DESCRIPTION
    "LegGen Workbench evolves gaits for simulated four- and six-legged\n"
    "robots with a genetic algorithm (or CMA-ES) in ODE: design a robot,\n"
    "watch evolution live, replay and export the best gaits, and run\n"
    "whole experiment batches headless, on one machine or a cluster;\n"
    "robots leave as URDF, SDF or MJCF for ROS, Gazebo and MuJoCo.")
string(REPLACE ";" "" CPACK_PACKAGE_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION}")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# What the libraries do not say: Qt's platform plugins (the window's connection to the display).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)
