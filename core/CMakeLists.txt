# semgrasp_core: the whole method, with no Qt and no VTK. Public headers expose Eigen and the
# standard library only; assimp, Embree, OSMesa and JSON stay inside the .cpp files.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PNG REQUIRED)
# Qhull's reentrant C library (grasp wrench space hulls); used only inside core/quality/*.cpp.
find_package(Qhull CONFIG REQUIRED)
find_package(Threads REQUIRED)

# Sources are globbed so that a new file in a stage folder needs no edit here.
file(GLOB_RECURSE SEMGRASP_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(semgrasp_core ${SEMGRASP_CORE_SOURCES})

target_include_directories(semgrasp_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(semgrasp_core
  PUBLIC SEMGRASP_MODEL_DIR="${SEMGRASP_MODEL_DIR}"
  PRIVATE SEMGRASP_VERSION="${PROJECT_VERSION}")
target_link_libraries(semgrasp_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE assimp::assimp embree nlohmann_json::nlohmann_json PNG::PNG Qhull::qhull_r ${CMAKE_DL_LIBS})
semgrasp_warnings(semgrasp_core)

# Hand model (URDF) and collision/distance (FCL), kept private like the others.
find_package(fcl REQUIRED)
find_package(urdfdom REQUIRED)
target_link_libraries(semgrasp_core PRIVATE fcl urdfdom::urdfdom_model)

# The semantic grasp database (SQLite).
find_package(SQLite3 REQUIRED)
target_link_libraries(semgrasp_core PRIVATE SQLite::SQLite3)
