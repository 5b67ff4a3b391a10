# The installable package: `cmake --install build/release --prefix P`, then an out-of-tree
# project does find_package(t800emu CONFIG REQUIRED) and links t800emu::emulator (every layer
# and the session API, the trace writers and the pictures) and, for the shipped controllers and mappings, t800emu::kernels.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(t800emu_emulator INTERFACE)
target_link_libraries(t800emu_emulator INTERFACE t800emu_session t800emu_trace t800emu_picture t800emu_host)
set_target_properties(t800emu_emulator PROPERTIES EXPORT_NAME emulator)
set_target_properties(t800emu_kernels PROPERTIES EXPORT_NAME kernels)
add_library(t800emu::emulator ALIAS t800emu_emulator)
add_library(t800emu::kernels ALIAS t800emu_kernels)

set(T800EMU_LAYERS t800emu_options t800emu_sim t800emu_host t800emu_occam t800emu_t800 t800emu_link t800emu_net_topology t800emu_net
                   t800emu_report t800emu_trace t800emu_picture t800emu_program t800emu_session t800emu_occam2 t800emu_emulator t800emu_kernels)
install(TARGETS ${T800EMU_LAYERS} t800emu EXPORT t800emuTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir emulator occam_kernels)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/t800emu/${dir}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(EXPORT t800emuTargets NAMESPACE t800emu:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/t800emu)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/t800emuConfig.cmake.in ${PROJECT_BINARY_DIR}/t800emuConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/t800emu)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/t800emuConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/t800emuConfig.cmake ${PROJECT_BINARY_DIR}/t800emuConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/t800emu)
