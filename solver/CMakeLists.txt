# surge_solver: the WCSPH solver, bodies (ODE), output and restart.
file(GLOB_RECURSE SURGE_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(surge_solver STATIC ${SURGE_SOLVER_SOURCES})
target_include_directories(surge_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(surge_solver PUBLIC surge_core OpenMP::OpenMP_CXX PkgConfig::ODE
  PRIVATE CLI11::CLI11)
# The SPH pair loop is vectorised only when sqrt need not set errno (we never read errno;
# results are unchanged, so bit-identity between thread counts is unaffected).
target_compile_options(surge_solver PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>)
# The pair loops (wcsph_interact.cpp) may fuse multiply-adds: each particle's rates come from
# the same code whatever the thread count, so results stay bit-identical for a given binary
# (the file's header says why the rest of the solver keeps -ffp-contract=off).
# -fno-trapping-math lets GCC compute both sides of a masked lane (r >= 2h, v_ab·r_ab >= 0)
# and select, as the pair loop is written to be computed: with the default, a float
# operation that might raise an exception is not executed speculatively, so on processors
# without AVX-512 masked operations (AVX2) the block of 8 lanes stays scalar (GCC: "control
# flow in loop"). We never read the floating-point exception flags; the values computed
# are the same operations, only their order of evaluation within a lane's select changes.
set_source_files_properties(src/wcsph/wcsph_interact.cpp PROPERTIES COMPILE_OPTIONS
  "$<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=fast;-fno-trapping-math;-mprefer-vector-width=512>")
