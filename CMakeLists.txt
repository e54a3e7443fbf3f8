cmake_minimum_required(VERSION 3.25)
project(quern VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUERN_WERROR "Treat warnings as errors (on in CI)" OFF)
option(QUERN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QUERN_FUZZ "Build the fuzz targets with libFuzzer (clang) and fuzz each in a smoke test" OFF)
option(QUERN_PCH "Precompile the heavy headers of the engine and of the tests" OFF)
option(QUERN_BUILD_TESTS "Build the tests" ON)
option(QUERN_BUILD_BENCH "Build the benchmarks" ON)

include(cmake/QuernWarnings.cmake)
# The standard headers most sources include, for the precompiled headers (QUERN_PCH).
set(QUERN_PCH_STD_HEADERS <algorithm> <array> <cmath> <filesystem> <fstream> <functional> <limits> <map>
                          <memory> <optional> <sstream> <stdexcept> <string> <vector>)

find_package(PkgConfig REQUIRED)
# Debian's BulletConfig.cmake is broken and FindBullet only finds the float libraries.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(NLopt REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)
find_package(LibLZMA REQUIRED)

# Debian's python3 (not a pyenv shim) carries python3-matplotlib and python3-vtk9.
find_program(QUERN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT QUERN_PYTHON)
  find_program(QUERN_PYTHON NAMES python3 REQUIRED)
endif()

add_subdirectory(engine)
add_subdirectory(tools)
add_subdirectory(python)
add_subdirectory(examples)

if(QUERN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# cmake --install: the public headers, the libraries behind them, the command line and the Python
# module (python/CMakeLists.txt). A program links quern_api, quern_generators and quern_engine and
# their dependencies (tests/install/install_test.sh shows the line).
install(DIRECTORY include/quern DESTINATION include)
install(TARGETS quern RUNTIME DESTINATION bin)
install(TARGETS quern_api quern_generators quern_engine ARCHIVE DESTINATION lib)
