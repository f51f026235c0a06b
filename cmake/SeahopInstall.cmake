# Install rules shared by the module folders. Each module library is installed with its public headers and
# exported as seahop::<module> in an export set of its own, so that a user of seahop::models loads (and
# needs the dependencies of) models alone; cmake/seahopConfig.cmake.in finds what each one needs.
set(SEAHOP_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/seahop)
set_property(GLOBAL PROPERTY SEAHOP_INSTALLED_MODULES "")

# seahop_install_module(models): the target seahop_models, its headers in models/include.
function(seahop_install_module module)
  set(target seahop_${module})
  # Position independent: the static libraries are linked into the Python module and users' shared objects.
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${module} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${target} EXPORT seahop-${module} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
                                                    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT seahop-${module} NAMESPACE seahop:: FILE seahop-${module}-targets.cmake
          DESTINATION ${SEAHOP_CMAKE_INSTALL_DIR})
  set_property(GLOBAL APPEND PROPERTY SEAHOP_INSTALLED_MODULES ${module})
endfunction()

# The package files (seahopConfig.cmake, seahopConfigVersion.cmake); called once all modules are added.
function(seahop_install_package)
  include(CMakePackageConfigHelpers)
  get_property(SEAHOP_MODULES GLOBAL PROPERTY SEAHOP_INSTALLED_MODULES)
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/seahopConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/seahopConfig.cmake
                                INSTALL_DESTINATION ${SEAHOP_CMAKE_INSTALL_DIR})
  # 0.x: a minor version may change the API, so 0.1 accepts 0.1.* only.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/seahopConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/seahopConfig.cmake ${PROJECT_BINARY_DIR}/seahopConfigVersion.cmake
          DESTINATION ${SEAHOP_CMAKE_INSTALL_DIR})
endfunction()
