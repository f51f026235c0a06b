# Every cli/cmd_*.cpp registers its subcommands with the registry in commands.h at static-initialisation
# time, so a module adds its commands by adding one file here and nothing else.
file(GLOB SEAHOP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(seahop main.cpp common.cpp ${SEAHOP_CLI_SOURCES})
target_link_libraries(seahop PRIVATE seahop::models CLI11::CLI11)
foreach(lib ocp reach sysid)
  if(TARGET seahop_${lib})
    target_link_libraries(seahop PRIVATE seahop_${lib})
  endif()
endforeach()
# The MPI engine of `seahop sweep` (cmd_sweep_mpi.cpp): libmpi (C API) in the command only, so no library,
# test or example carries it, and nothing but the sweep under mpirun/srun initialises MPI.
if(MPI_CXX_FOUND)
  target_link_libraries(seahop PRIVATE MPI::MPI_CXX)
  target_compile_definitions(seahop PRIVATE SEAHOP_HAVE_MPI)
endif()
