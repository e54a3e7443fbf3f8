# The engine library: every folder but api/, which is the public API's implementation (below).
file(GLOB_RECURSE QUERN_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER QUERN_ENGINE_SOURCES EXCLUDE REGEX "/engine/api/")
add_library(quern_engine STATIC ${QUERN_ENGINE_SOURCES})
target_include_directories(quern_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(quern_engine
  PUBLIC Eigen3::Eigen PkgConfig::BULLET OpenMP::OpenMP_CXX
  PRIVATE assimp::assimp LibLZMA::LibLZMA yaml-cpp nlohmann_json::nlohmann_json quern_warnings quern_sanitize)
target_compile_definitions(quern_engine PUBLIC QUERN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(QUERN_PCH)
  target_precompile_headers(quern_engine PRIVATE <Eigen/Dense> <Eigen/Geometry> <Eigen/Eigenvalues>
                            ${QUERN_PCH_STD_HEADERS})
endif()
# The Python module and the shared library link these static libraries.
set_target_properties(quern_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The public API (include/quern/): engine/api over the engine and the project's generators.
file(GLOB QUERN_API_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/api/*.cpp)
add_library(quern_api STATIC ${QUERN_API_SOURCES})
target_include_directories(quern_api PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(quern_api PUBLIC quern_engine PRIVATE quern_generators yaml-cpp
                      nlohmann_json::nlohmann_json quern_warnings quern_sanitize)
set_target_properties(quern_api PROPERTIES POSITION_INDEPENDENT_CODE ON)
