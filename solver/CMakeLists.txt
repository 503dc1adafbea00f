# The SPH library: Eigen, OpenMP, Highway (the SIMD neighbour passes), coastal/ (linear wave theory) and {fmt} (messages) only. No JSON, no GL, no files, no printing.
file(GLOB OVERTOP_SOLVER_SOURCES CONFIGURE_DEPENDS *.cpp probes/*.cpp)
add_library(overtop_solver STATIC ${OVERTOP_SOLVER_SOURCES})
target_include_directories(overtop_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(overtop_solver PUBLIC overtop_coastal Eigen3::Eigen OpenMP::OpenMP_CXX
                                     PRIVATE fmt::fmt hwy::hwy overtop_warnings overtop_sanitize)
# Each pair term of the SIMD passes rounds as the scalar loops' (the tests compare them): no
# a·b + c fused into one FMA rounding (the ISO C++ mode already says so; stated because it matters).
set_source_files_properties(rates_simd.cpp neighbour_sums_simd.cpp wall_extrapolation_simd.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
target_link_libraries(overtop_solver INTERFACE overtop_sanitize)
