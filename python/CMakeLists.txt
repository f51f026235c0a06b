# The Python module `seahop`: build/python/seahop/ (PYTHONPATH=build/python), installed into the
# site-packages folder of the prefix. It runs the very commands of the `seahop` executable (seahop_cli).
#
# Debian's interpreter: /usr/bin/python3 carries python3-numpy and the headers of python3-dev, while an
# interpreter earlier on PATH (pyenv, a virtualenv) may have neither. Pass -DPython3_EXECUTABLE=... to use
# another one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(seahop_python MODULE NO_EXTRAS seahop_module.cpp apex_batch.cpp)
seahop_driver_code(seahop_python)
target_link_libraries(seahop_python PRIVATE seahop_cli seahop_parallel_no_mpi)  # the commands without their MPI engine
set_target_properties(seahop_python PROPERTIES OUTPUT_NAME _seahop CXX_VISIBILITY_PRESET hidden
                                               LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/seahop)
configure_file(seahop/__init__.py ${CMAKE_CURRENT_BINARY_DIR}/seahop/__init__.py COPYONLY)

# Where `cmake --install` puts the package, relative to the prefix: what this interpreter searches below
# a prefix (Debian: lib/python3.X/dist-packages, elsewhere lib/python3.X/site-packages).
if(NOT SEAHOP_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
            "import sysconfig as s; v = s.get_config_var('py_version_short'); print(('lib/python%s/dist-packages' if 'posix_local' in s.get_scheme_names() else 'lib/python%s/site-packages') % v)"
    OUTPUT_VARIABLE _dir OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(SEAHOP_PYTHON_INSTALL_DIR ${_dir} CACHE STRING "Python package folder below the install prefix")
endif()
install(TARGETS seahop_python LIBRARY DESTINATION ${SEAHOP_PYTHON_INSTALL_DIR}/seahop)
install(FILES seahop/__init__.py DESTINATION ${SEAHOP_PYTHON_INSTALL_DIR}/seahop)
set(SEAHOP_PYTHON_INSTALL_DIR ${SEAHOP_PYTHON_INSTALL_DIR} PARENT_SCOPE)
