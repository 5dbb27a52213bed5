# The generators of the bundled procedural objects (mugs, handsets, handles, drills): not part of
# the method, so not in semgrasp_core. `semgrasp make-objects` and the tests that make unseen
# shapes use them.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB SEMGRASP_SHAPES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shapes/*.cpp)
add_library(semgrasp_shapes STATIC ${SEMGRASP_SHAPES_SOURCES})
target_include_directories(semgrasp_shapes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(semgrasp_shapes PUBLIC semgrasp_core PRIVATE nlohmann_json::nlohmann_json)
semgrasp_warnings(semgrasp_shapes)
