# seahop::parallel: the execution layer (batches of independent tasks on threads or worker processes, the
# wire codec of their results, farms of journaled tasks on local workers).
file(GLOB SEAHOP_PARALLEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(seahop_parallel ${SEAHOP_PARALLEL_SOURCES})
add_library(seahop::parallel ALIAS seahop_parallel)
seahop_install_module(parallel)
find_package(Threads REQUIRED)
target_link_libraries(seahop_parallel PUBLIC seahop::base PRIVATE Threads::Threads)

# The MPI engine of a farm (farm_mpi.h), linked only by executables: seahop_parallel_mpi with libmpi (C API)
# when MPI was found, seahop_parallel_no_mpi the same file built without it (its engine then says so), for
# the Python module and the tests. So no library, test or the Python module carries libmpi.
add_library(seahop_parallel_mpi OBJECT mpi/farm_mpi.cpp)
add_library(seahop_parallel_no_mpi OBJECT mpi/farm_mpi.cpp)
foreach(t seahop_parallel_mpi seahop_parallel_no_mpi)
  set_target_properties(${t} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(${t} PUBLIC seahop::parallel)
endforeach()
if(MPI_CXX_FOUND)
  target_link_libraries(seahop_parallel_mpi PUBLIC MPI::MPI_CXX)
  target_compile_definitions(seahop_parallel_mpi PRIVATE SEAHOP_HAVE_MPI)
endif()
