find_package(nlohmann_json 3 REQUIRED)

file(GLOB SEMGRASP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
# OBJECT, not STATIC: commands register themselves from static initialisers, which a static
# library would drop.
add_library(semgrasp_cli OBJECT ${SEMGRASP_CLI_SOURCES})
target_include_directories(semgrasp_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(semgrasp_cli PUBLIC semgrasp_core semgrasp_shapes nlohmann_json::nlohmann_json)
target_compile_definitions(semgrasp_cli PRIVATE SEMGRASP_CLI_VERSION="${PROJECT_VERSION}")
semgrasp_warnings(semgrasp_cli)

add_executable(semgrasp semgrasp_main.cpp)
target_link_libraries(semgrasp PRIVATE semgrasp_cli)
semgrasp_warnings(semgrasp)

# The desktop app (Qt6 + VTK): app/gui/main_window.* composes the widgets over the windowless
# session (app/session: no widgets, so tests build it without a window); main.cpp is the shell.
if(SEMGRASP_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Core Gui)  # Gui for QUndoStack only: no window in the session
  add_library(semgrasp_session STATIC session/grasp_session.cpp session/grasp_session.h session/worker_job.h
              session/map_document.cpp session/map_document.h session/map_commands.cpp session/map_commands.h
              session/plan_session.cpp session/plan_session.h session/plan_counterpart.cpp session/plan_counterpart.h
              session/object_loading.cpp session/object_loading.h session/frame_session.cpp session/frame_session.h)
  set_target_properties(semgrasp_session PROPERTIES AUTOMOC ON)
  target_include_directories(semgrasp_session PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(semgrasp_session PUBLIC semgrasp_core Qt6::Core Qt6::Gui)
  semgrasp_warnings(semgrasp_session)
  add_library(semgrasp_gui STATIC gui/main_window.cpp gui/main_window.h gui/main_window_planning.cpp
              gui/main_window_maps.cpp gui/main_window_compare.cpp gui/main_window_settings.cpp gui/main_window_object.cpp
              gui/main_window_authoring.cpp gui/main_window_approach.cpp gui/main_window_docks.cpp gui/main_window_menus.cpp
              gui/main_window_frame.cpp gui/command_line.cpp gui/command_line.h)
  set_target_properties(semgrasp_gui PROPERTIES AUTOMOC ON)
  # Planning reports, grasp records and the database are core's: the app does not contain the CLI.
  target_link_libraries(semgrasp_gui PUBLIC semgrasp_widgets semgrasp_session)
  semgrasp_warnings(semgrasp_gui)
  add_executable(semgrasp-app gui/main.cpp)
  target_link_libraries(semgrasp-app PRIVATE semgrasp_gui)
  semgrasp_warnings(semgrasp-app)
endif()
