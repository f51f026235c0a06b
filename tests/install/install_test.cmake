# cmake -DBUILD=... -DSOURCE=... -DWORK=... -DGENERATOR=... [-DLAUNCHER=ccache] [-DPYTHON=... -DPYTHON_DIR=...]
#       -P install_test.cmake
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
foreach(f bin/seahop include/seahop/models/simulator.h include/seahop/reach/families.h
          lib/cmake/seahop/seahopConfig.cmake lib/cmake/seahop/seahopConfigVersion.cmake
          lib/cmake/seahop/seahop-models-targets.cmake)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

# The downstream project, against the prefix only.
set(launcher "")
if(LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run(${CMAKE_COMMAND} -S ${SOURCE}/examples/downstream -B ${WORK}/downstream -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} ${launcher})
run(${CMAKE_COMMAND} --build ${WORK}/downstream)
run(${WORK}/downstream/apex_step)
set(downstream "${out}")
message(STATUS "downstream apex_step:\n${downstream}")
run(${prefix}/bin/seahop apex --preset initial --apex 1.0,0.7 --alpha-td neutral --motion accel --t0 0.05
    --amp 0.08 --json)
set(cli "${out}")
string(JSON status GET "${downstream}" status)
if(NOT status STREQUAL "ok")
  message(FATAL_ERROR "downstream status ${status}")
endif()
foreach(key x xdot y)
  string(JSON a GET "${downstream}" apex_out ${key})
  string(JSON b GET "${cli}" apex_out ${key})
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "downstream apex_out.${key} ${a} != installed seahop apex ${b}")
  endif()
endforeach()

# The umbrella target links every module with its dependencies.
run(${CMAKE_COMMAND} -S ${CMAKE_CURRENT_LIST_DIR}/umbrella -B ${WORK}/umbrella -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix} ${launcher})
run(${CMAKE_COMMAND} --build ${WORK}/umbrella)
run(${WORK}/umbrella/umbrella)
message(STATUS "umbrella: ${out}")

# A user of seahop::models alone needs only what models needs.
file(WRITE ${WORK}/models_only/CMakeLists.txt
     "cmake_minimum_required(VERSION 3.18)\nproject(models_only LANGUAGES CXX)\n"
     "find_package(seahop 0.1 CONFIG REQUIRED COMPONENTS models)\n"
     "if(NOT TARGET seahop::models OR TARGET seahop::ocp OR TARGET seahop::reach)\n"
     "  message(FATAL_ERROR \"COMPONENTS models loaded the wrong targets\")\nendif()\n")
run(${CMAKE_COMMAND} -S ${WORK}/models_only -B ${WORK}/models_only/build -G ${GENERATOR} -DCMAKE_PREFIX_PATH=${prefix})
file(READ ${WORK}/models_only/build/CMakeCache.txt cache)
foreach(dep Ceres_DIR CGAL_DIR IPOPT)
  string(FIND "${cache}" "${dep}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "find_package(seahop COMPONENTS models) looked for ${dep}")
  endif()
endforeach()

# The Python module from the prefix.
if(PYTHON AND PYTHON_DIR)
  set(ENV{PYTHONPATH} ${prefix}/${PYTHON_DIR})
  file(WRITE ${WORK}/import_seahop.py
       "import sys\nimport seahop\n"
       "assert seahop.__file__.startswith(sys.argv[1]), seahop.__file__\n"
       "r = seahop.apex(preset='initial', apex=(1.0, 0.7), motion='accel', t0=0.05, amp=0.08)\n"
       "print(repr(r['apex_out']['xdot']))\n")
  run(${PYTHON} ${WORK}/import_seahop.py ${prefix})
  string(STRIP "${out}" py)
  string(JSON b GET "${cli}" apex_out xdot)
  if(NOT py EQUAL b)
    message(FATAL_ERROR "installed Python module xdot ${py} != installed seahop apex ${b}")
  endif()
  message(STATUS "import seahop from ${prefix}/${PYTHON_DIR}: apex_out.xdot = ${py}")
endif()
