# Qt6 + VTK widgets over core/: one widget per concern, each usable and testable alone.
# Debian 12's VTK Qt widget is built for Qt5, so widgets/vtk_gl_widget.* is the project's own bridge.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets)
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonTransforms FiltersCore FiltersSources FiltersGeneral
  RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType InteractionStyle)

file(GLOB SEMGRASP_WIDGET_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(semgrasp_widgets STATIC ${SEMGRASP_WIDGET_SOURCES})
set_target_properties(semgrasp_widgets PROPERTIES AUTOMOC ON)
target_include_directories(semgrasp_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(semgrasp_widgets PUBLIC semgrasp_core Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS semgrasp_widgets MODULES ${VTK_LIBRARIES})
semgrasp_warnings(semgrasp_widgets)
