# The `overtop` executable. nlohmann-json and CLI11 live here only.
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)

file(GLOB OVERTOP_APP_SOURCES CONFIGURE_DEPENDS *.cpp)
list(REMOVE_ITEM OVERTOP_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(overtop_app STATIC ${OVERTOP_APP_SOURCES})
target_include_directories(overtop_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(overtop_app PUBLIC overtop_solver nlohmann_json::nlohmann_json
                                  PRIVATE overtop_warnings overtop_sanitize)
if(OVERTOP_BUILD_RENDER)
  target_link_libraries(overtop_app PUBLIC overtop_render)
  target_compile_definitions(overtop_app PUBLIC OVERTOP_HAS_RENDER=1)
endif()

add_executable(overtop main.cpp)
target_link_libraries(overtop PRIVATE overtop_app CLI11::CLI11 overtop_warnings overtop_sanitize)
