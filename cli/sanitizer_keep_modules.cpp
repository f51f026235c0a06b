// Sanitizer builds only (SEAHOP_SANITIZE): shared objects loaded at run time are never unloaded. A block that
// a library allocates and holds until exit is a leak LeakSanitizer must be able to attribute: once its
// library is unloaded, the report's stack says "<unknown module>" and no suppression (.ci/lsan.supp) can
// match it. Open MPI unloads its components at MPI_Finalize, and with its PMIx component the PMIx library,
// which holds one such block per rank. Defined in the executable, this dlclose takes precedence over
// glibc's for every library the process loads.
extern "C" int dlclose(void* /*handle*/) { return 0; }
