# The SPH library: Eigen, OpenMP, Highway (the SIMD neighbour passes), coastal/ (linear wave theory) and {fmt} (messages) only. No JSON, no GL, no files, no printing.
file(GLOB OVERTOP_SOLVER_SOURCES CONFIGURE_DEPENDS *.cpp probes/*.cpp)
add_library(overtop_solver STATIC ${OVERTOP_SOLVER_SOURCES})
target_include_directories(overtop_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(overtop_solver PUBLIC overtop_coastal Eigen3::Eigen OpenMP::OpenMP_CXX
                                     PRIVATE fmt::fmt hwy::hwy overtop_warnings overtop_sanitize)
# The SIMD passes fuse a·b + c where they say so (Highway's MulAdd, one rounding where the
# machine has FMA), nowhere else: no contraction by the compiler (the ISO C++ mode already says
# so; stated because the tests compare these passes with the scalar loops).
set_source_files_properties(rates_simd.cpp neighbour_sums_simd.cpp wall_extrapolation_simd.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
target_link_libraries(overtop_solver INTERFACE overtop_sanitize)
