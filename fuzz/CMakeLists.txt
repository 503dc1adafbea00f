# libFuzzer targets (issue 27 part 5), built apart from the main tree with Debian's clang:
#   CXX=clang++ cmake -S fuzz -B build-fuzz -G Ninja && cmake --build build-fuzz
# Only the sources the four parsers reach (the solver for the checker, coastal, app/preset,
# the CSV reader, the gui script parser); no render, video or GL. scripts/fuzz.sh runs them.
cmake_minimum_required(VERSION 3.25)
project(overtop_fuzz LANGUAGES CXX)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): CXX=clang++ cmake -S fuzz -B build-fuzz")
endif()
get_filename_component(OVERTOP_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(fmt REQUIRED)

file(GLOB fuzzed_sources CONFIGURE_DEPENDS
     ${OVERTOP_ROOT}/solver/*.cpp ${OVERTOP_ROOT}/solver/probes/*.cpp ${OVERTOP_ROOT}/coastal/*.cpp
     ${OVERTOP_ROOT}/app/preset/*.cpp)
list(APPEND fuzzed_sources ${OVERTOP_ROOT}/app/io/csv_reader.cpp ${OVERTOP_ROOT}/app/gui/script.cpp)
add_library(overtop_fuzzed STATIC ${fuzzed_sources})
target_compile_features(overtop_fuzzed PUBLIC cxx_std_20)
target_include_directories(overtop_fuzzed PUBLIC ${OVERTOP_ROOT})
# Coverage for libFuzzer, and ASan + UBSan with UB fatal, so that any finding stops the run.
# No OpenMP: clang's libomp is not installed, and the checker runs no parallel loop worth it.
target_compile_options(overtop_fuzzed PUBLIC -g -O1 -fsanitize=fuzzer-no-link,address,undefined
                                             -fno-sanitize-recover=undefined -Wno-unknown-pragmas)
target_link_options(overtop_fuzzed PUBLIC -fsanitize=address,undefined)
target_link_libraries(overtop_fuzzed PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt)

foreach(target preset_loader set_override csv_reader gui_script)
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(fuzz_${target} PRIVATE overtop_fuzzed)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
