# `cmake --install build [--prefix P]` (DESTDIR honoured): the box's programs, the default
# content (the blobs the build made), the board files and the systemd unit, at the paths
# guide-appliance looks in when the command line names none (firmware/service/system_paths.hpp):
#   bin/guide-appliance, bin/kiosk-update, bin/blobtool
#   share/guide-kiosk/content/{motion.blob,map.blob,poster.png,character.blob}
#   share/guide-kiosk/boards/{sim,vm}/...     the shipped boards, as examples
#   etc/guide-kiosk/board.toml                the box's board (the sim board until the installer
#                                             puts its own there)
#   lib/systemd/system/guide-kiosk.service
# With --prefix /usr at configure time, etc/ and var/ are the system's /etc and /var.
if(KIOSK_FUZZ)
  return()
endif()
include(GNUInstallDirs)

if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(kiosk_etc /etc)
else()
  set(kiosk_etc ${CMAKE_INSTALL_SYSCONFDIR})
endif()

install(TARGETS guide-appliance kiosk-update blobtool RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_BINARY_DIR}/data/motion.blob ${CMAKE_BINARY_DIR}/data/map.blob ${CMAKE_BINARY_DIR}/data/poster.png
              ${CMAKE_BINARY_DIR}/data/character.blob
        DESTINATION ${CMAKE_INSTALL_DATADIR}/guide-kiosk/content)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/guide-kiosk/boards)
install(DIRECTORY sim vm DESTINATION ${CMAKE_INSTALL_DATADIR}/guide-kiosk/boards
        FILES_MATCHING PATTERN "*.toml" PATTERN "README.md")
install(FILES sim/board.toml DESTINATION ${kiosk_etc}/guide-kiosk)
configure_file(systemd/guide-kiosk.service.in ${CMAKE_CURRENT_BINARY_DIR}/guide-kiosk.service @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/guide-kiosk.service DESTINATION lib/systemd/system)
