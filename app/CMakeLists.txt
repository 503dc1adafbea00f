# The `overtop` executable. nlohmann-json and CLI11 live here only. One folder per feature:
# preset/ (JSON to specs, --set), run/ (the run pipeline), io/ (CSV, VTK), report/ (the
# overtopping report), compare/, gui/ (its own target, below).
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)

set(OVERTOP_APP_SOURCES)
foreach(folder preset run io report compare)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*.cpp)
  list(APPEND OVERTOP_APP_SOURCES ${sources})
endforeach()
add_library(overtop_app STATIC ${OVERTOP_APP_SOURCES})
target_include_directories(overtop_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(overtop_app PUBLIC overtop_solver overtop_coastal nlohmann_json::nlohmann_json fmt::fmt
                                  PRIVATE overtop_warnings overtop_sanitize)
if(OVERTOP_BUILD_RENDER)
  target_link_libraries(overtop_app PUBLIC overtop_render)
  target_compile_definitions(overtop_app PUBLIC OVERTOP_HAS_RENDER=1)
endif()

# `overtop gui`: a GLFW window with no GL context, frames put on screen with plain X11, panels
# through Debian's libimgui. Never libGL: its gl* symbols clash with libOSMesa's.
set(OVERTOP_GUI OFF)
if(OVERTOP_BUILD_RENDER)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GLFW3 IMPORTED_TARGET glfw3)
  pkg_check_modules(X11 IMPORTED_TARGET x11)
  pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
  if(GLFW3_FOUND AND X11_FOUND AND IMGUI_FOUND)
    set(OVERTOP_GUI ON)
  endif()
endif()
if(OVERTOP_GUI)
  file(GLOB OVERTOP_GUI_SOURCES CONFIGURE_DEPENDS gui/*.cpp)
  add_library(overtop_gui STATIC ${OVERTOP_GUI_SOURCES})
  target_link_libraries(overtop_gui PUBLIC overtop_app
                                    PRIVATE PkgConfig::GLFW3 PkgConfig::X11 PkgConfig::IMGUI
                                            overtop_warnings overtop_sanitize)
  target_compile_definitions(overtop_gui PUBLIC OVERTOP_HAS_GUI=1)
else()
  message(STATUS "overtop gui: off (needs libglfw3-dev, libx11-dev, libimgui-dev and the renderer)")
endif()

# `mpirun -np N overtop compare …`: members spread over MPI ranks (app/cluster), built when
# Open MPI is found. Without mpirun the program never calls MPI.
find_package(MPI COMPONENTS CXX QUIET)
option(OVERTOP_MPI "Spread compare members over MPI ranks (needs libopenmpi-dev)" ${MPI_CXX_FOUND})
if(OVERTOP_MPI)
  find_package(MPI COMPONENTS CXX REQUIRED)
  file(GLOB OVERTOP_CLUSTER_SOURCES CONFIGURE_DEPENDS cluster/*.cpp)
  add_library(overtop_cluster STATIC ${OVERTOP_CLUSTER_SOURCES})
  target_link_libraries(overtop_cluster PUBLIC overtop_app MPI::MPI_CXX
                                        PRIVATE overtop_warnings overtop_sanitize)
  target_compile_definitions(overtop_cluster PUBLIC OVERTOP_HAS_MPI=1)
else()
  message(STATUS "overtop compare over MPI: off (needs libopenmpi-dev)")
endif()

add_executable(overtop main.cpp)
target_link_libraries(overtop PRIVATE overtop_app CLI11::CLI11 overtop_warnings overtop_sanitize)
target_compile_definitions(overtop PRIVATE OVERTOP_VERSION="${PROJECT_VERSION}")
if(OVERTOP_GUI)
  target_link_libraries(overtop PRIVATE overtop_gui)
endif()
if(OVERTOP_MPI)
  target_link_libraries(overtop PRIVATE overtop_cluster)
endif()
