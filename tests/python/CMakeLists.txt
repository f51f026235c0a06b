# pytest of the Python module, one ctest test per file (they run in parallel under ctest -j), against the
# `seahop` executable of this build (no __pycache__ left in the source tree).
file(GLOB SEAHOP_PYTESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test ${SEAHOP_PYTESTS})
  get_filename_component(name ${test} NAME_WE)
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test})
  set_tests_properties(python_${name} PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SEAHOP_BIN=$<TARGET_FILE:seahop>;PYTHONDONTWRITEBYTECODE=1")
endforeach()
