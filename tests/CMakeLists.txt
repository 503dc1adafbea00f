# CTest labels (DESIGN §5): unit, render, e2e, physics run in CI; validation by hand.
find_package(GTest REQUIRED)
include(GoogleTest)

# Longest a single test of each label may run here (CTest TIMEOUT), well above its runs:
# validation's Grilli test at dr0 = 1 cm took 2 h 41 min with two threads.
set(OVERTOP_TIMEOUT_unit 120)
set(OVERTOP_TIMEOUT_render 300)
set(OVERTOP_TIMEOUT_e2e 600)
set(OVERTOP_TIMEOUT_physics 900)
set(OVERTOP_TIMEOUT_validation 21600)

# One gtest executable per folder; every test in it carries that folder's label.
function(overtop_test_folder folder label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(exe overtop_${folder}_tests)
  add_executable(${exe} ${sources})
  target_link_libraries(${exe} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main
                                       overtop_warnings overtop_sanitize)
  target_compile_definitions(${exe} PRIVATE
    OVERTOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OVERTOP_BINARY="$<TARGET_FILE:overtop>"
    OVERTOP_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/${folder}-output")
  # Most tests run the solver in-process, with the renderer's llvmpipe and x264 beside it:
  # idle OpenMP threads must sleep there as they do in `overtop` (app/main.cpp).
  gtest_discover_tests(${exe} PROPERTIES LABELS ${label} ENVIRONMENT OMP_WAIT_POLICY=passive
                       TIMEOUT ${OVERTOP_TIMEOUT_${label}} DISCOVERY_TIMEOUT 60)
endfunction()

set(app_libraries overtop_app)
if(TARGET overtop_gui)
  list(APPEND app_libraries overtop_gui)
endif()
if(TARGET overtop_cluster)
  list(APPEND app_libraries overtop_cluster)
endif()
overtop_test_folder(unit unit overtop_solver)
overtop_test_folder(coastal unit overtop_coastal)
overtop_test_folder(app unit ${app_libraries})
if(OVERTOP_BUILD_RENDER)
  overtop_test_folder(render render overtop_render)
endif()
overtop_test_folder(e2e e2e ${app_libraries})
# physics drives solver::Simulation directly (tests/support/solver_run.h); of overtop_app it uses the
# preset loader alone (app/preset, which has no target of its own, and the io/csv_reader it calls).
overtop_test_folder(physics physics overtop_solver overtop_coastal overtop_app)
overtop_test_folder(validation validation overtop_app)
