# `cmake --install` into a temporary prefix, then examples/downstream configured, built and run against it
# (its apex step must equal the installed `seahop apex`), a program linking the umbrella seahop::seahop,
# a COMPONENTS models configure that must not look
# for Ceres or CGAL, and `import seahop` from the prefix.
add_test(NAME install_downstream
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -DGENERATOR=${CMAKE_GENERATOR}
                 -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DPYTHON=${Python3_EXECUTABLE}
                 -DPYTHON_DIR=${SEAHOP_PYTHON_INSTALL_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install_downstream PROPERTIES TIMEOUT 600)
