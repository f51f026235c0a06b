include(GoogleTest)
if(SEAHOP_SANITIZE)
  add_compile_definitions(SEAHOP_SANITIZER_PASS)  # tests/support/sanitizer_pass.h
endif()
# One test executable per module folder (tests/<module>/CMakeLists.txt), each owned by its module.
foreach(module base plot models region parallel ocp reach deadbeat symmetry sweep sysid viability examples cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
# The Python module and the installed package (cmake --install, find_package(seahop), import seahop).
if(SEAHOP_PYTHON)
  add_subdirectory(python)
  if(NOT SEAHOP_SANITIZE)  # the docs' blocks (Python ones too) against the Release build
    add_subdirectory(docs)
  endif()
endif()
if(NOT SEAHOP_SANITIZE)  # see SEAHOP_SANITIZE in the top-level CMakeLists.txt
  add_subdirectory(install)
endif()
