# OpenGL drawing of snapshots through OSMesa, ImGui overlay, charts, PNG and video writers.
# Reads solver's Snapshot type only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
find_library(IMGUI_LIBRARY imgui REQUIRED)

file(GLOB OVERTOP_RENDER_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(overtop_render STATIC ${OVERTOP_RENDER_SOURCES})
target_include_directories(overtop_render PUBLIC ${PROJECT_SOURCE_DIR}
                                          PRIVATE ${STB_INCLUDE_DIR} ${IMGUI_INCLUDE_DIR})
target_compile_definitions(overtop_render PRIVATE
  OVERTOP_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
target_link_libraries(overtop_render PUBLIC overtop_solver
                                     PRIVATE PkgConfig::OSMESA PkgConfig::LIBAV ${IMGUI_LIBRARY}
                                             overtop_warnings overtop_sanitize)
