# The command line as a library (seahop_cli), linked by the `seahop` executable and the Python module, so
# both run the very same commands. Each cli/cmd_*.cpp defines the subcommands of one command and make_app()
# (app.cpp) adds them in a fixed order (commands.h). It is an object library, so that the executable and the
# Python module link the same objects.
file(GLOB SEAHOP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_library(seahop_cli OBJECT app.cpp common.cpp farm_command.cpp folder_swap.cpp option_effects.cpp output_session.cpp progress_line.cpp typos.cpp
                              viability_options.cpp
                              ${SEAHOP_CLI_SOURCES})
seahop_driver_code(seahop_cli)
set_target_properties(seahop_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)  # also in the Python module
target_include_directories(seahop_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(seahop_cli PUBLIC seahop::models seahop::plot seahop::region seahop::reach seahop::deadbeat
                                        seahop::symmetry seahop::sweep seahop::sysid seahop::viability seahop::parallel
                                        CLI11::CLI11)

# The farmed commands' MPI engine (seahop/parallel/farm_mpi.h) is linked by the executable only: the Python
# module and the tests link seahop_parallel_no_mpi, so nothing but a command under mpirun/srun initialises MPI.
add_executable(seahop main.cpp)
seahop_driver_code(seahop)
target_link_libraries(seahop PRIVATE seahop_cli seahop_parallel_mpi)
if(SEAHOP_SANITIZE)
  target_sources(seahop PRIVATE sanitizer_keep_modules.cpp)  # why: in the file
  target_link_options(seahop PRIVATE -Wl,--export-dynamic-symbol=dlclose)
endif()
install(TARGETS seahop RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
