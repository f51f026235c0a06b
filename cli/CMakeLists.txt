# The command line as a library (seahop_cli), linked by the `seahop` executable and the Python module, so
# both run the very same commands. Each cli/cmd_*.cpp defines the subcommands of one command and make_app()
# (app.cpp) adds them in a fixed order (commands.h). It is an object library, so that the executable and the
# Python module link the same objects.
file(GLOB SEAHOP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
list(REMOVE_ITEM SEAHOP_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cmd_sweep_mpi.cpp)  # below
add_library(seahop_cli OBJECT app.cpp common.cpp folder_swap.cpp output_session.cpp progress_line.cpp
                               ${SEAHOP_CLI_SOURCES})
seahop_driver_code(seahop_cli)
set_target_properties(seahop_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)  # also in the Python module
target_include_directories(seahop_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seahop_cli PUBLIC seahop::models seahop::plot seahop::region seahop::reach seahop::deadbeat
                                        seahop::symmetry seahop::sweep seahop::sysid seahop::viability CLI11::CLI11)

# The MPI engine of `seahop sweep` (cmd_sweep_mpi.cpp): libmpi (C API) in the command only, so no library,
# test, example or the Python module carries it, and nothing but the sweep under mpirun/srun initialises
# MPI. The others get the same file built without MPI (its engine then says so).
add_library(seahop_cli_sweep_mpi OBJECT cmd_sweep_mpi.cpp)
add_library(seahop_cli_sweep_no_mpi OBJECT cmd_sweep_mpi.cpp)
foreach(t seahop_cli_sweep_mpi seahop_cli_sweep_no_mpi)
  seahop_driver_code(${t})
  set_target_properties(${t} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(${t} PUBLIC seahop_cli)
endforeach()
if(MPI_CXX_FOUND)
  target_link_libraries(seahop_cli_sweep_mpi PUBLIC MPI::MPI_CXX)
  target_compile_definitions(seahop_cli_sweep_mpi PRIVATE SEAHOP_HAVE_MPI)
endif()

add_executable(seahop main.cpp)
seahop_driver_code(seahop)
target_link_libraries(seahop PRIVATE seahop_cli seahop_cli_sweep_mpi)
if(SEAHOP_SANITIZE)
  target_sources(seahop PRIVATE sanitizer_keep_modules.cpp)  # why: in the file
  target_link_options(seahop PRIVATE -Wl,--export-dynamic-symbol=dlclose)
endif()
install(TARGETS seahop RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
