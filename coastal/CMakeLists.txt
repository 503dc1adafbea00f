# Engineering formulas of coastal hydraulics: the standard library only (no JSON, no GL, no
# solver). The solver (wavemaker) and the app (reports) both use it.
file(GLOB OVERTOP_COASTAL_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(overtop_coastal STATIC ${OVERTOP_COASTAL_SOURCES})
target_include_directories(overtop_coastal PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(overtop_coastal PRIVATE overtop_warnings overtop_sanitize)
target_link_libraries(overtop_coastal INTERFACE overtop_sanitize)
