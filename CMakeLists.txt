cmake_minimum_required(VERSION 3.25)
project(overtop VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(OVERTOP_WERROR "Treat warnings as errors (CI)" OFF)
option(OVERTOP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OVERTOP_BUILD_RENDER "Build render/ and the parts of app/ that draw" ON)
option(OVERTOP_BUILD_TESTS "Build tests" ON)
option(OVERTOP_BUILD_BENCH "Build the Google Benchmark target" ON)

# Flag bundles as INTERFACE targets (pbrt-v4 style), linked PRIVATE by every target.
add_library(overtop_warnings INTERFACE)
target_compile_options(overtop_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local)
if(OVERTOP_WERROR)
  target_compile_options(overtop_warnings INTERFACE -Werror
    # GCC 12 false positives inside Eigen and libstdc++ headers at -O2/-O3:
    -Wno-error=maybe-uninitialized   # Eigen fixed-size temporaries (GCC bug 105562 family)
    -Wno-error=array-bounds          # std::vector/std::string inlining (GCC bug 107852)
    -Wno-error=stringop-overflow     # libstdc++ char_traits copy (GCC bug 106199)
    -Wno-error=restrict              # std::string operator+ (GCC bug 105329)
  )
endif()

add_library(overtop_sanitize INTERFACE)
if(OVERTOP_SANITIZE)
  target_compile_options(overtop_sanitize INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(overtop_sanitize INTERFACE -fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(fmt REQUIRED)
find_package(hwy REQUIRED)  # Highway: the SIMD rates pass, dispatched at run time

add_subdirectory(coastal)
add_subdirectory(solver)
if(OVERTOP_BUILD_RENDER)
  add_subdirectory(render)
endif()
add_subdirectory(app)

if(OVERTOP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OVERTOP_BUILD_BENCH AND OVERTOP_BUILD_RENDER)
  add_subdirectory(bench)
endif()
