find_package(GTest REQUIRED)
include(GoogleTest)

set(QUERN_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared folder with notes, anatomy and seeds")

# Every test links and defines the same, so one precompiled header of the heavy headers they all
# parse (gtest, gmock, Eigen, nlohmann json, std) serves them all (QUERN_PCH; README, Sanitizers
# and fuzzing, has the time it saves).
set(QUERN_TEST_LIBRARIES quern_api quern_engine quern_generators GTest::gtest GTest::gmock GTest::gtest_main
                         quern_warnings quern_sanitize yaml-cpp nlohmann_json::nlohmann_json)
set(QUERN_TEST_DEFINITIONS QUERN_SHARED_DIR="${QUERN_SHARED_DIR}" QUERN_PYTHON="${QUERN_PYTHON}"
                           QUERN_BINARY_DIR="${PROJECT_BINARY_DIR}" QUERN_VERSION="${PROJECT_VERSION}")
if(QUERN_PCH)
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp CONTENT "")
  add_library(quern_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_pch.cpp)
  target_link_libraries(quern_test_pch PRIVATE ${QUERN_TEST_LIBRARIES})
  target_compile_definitions(quern_test_pch PRIVATE ${QUERN_TEST_DEFINITIONS})
  target_precompile_headers(quern_test_pch PRIVATE <gtest/gtest.h> <gmock/gmock.h> <Eigen/Dense>
                            <Eigen/Geometry> <nlohmann/json.hpp> ${QUERN_PCH_STD_HEADERS})
endif()

# Tier-1 unit tests and tier-2 closed-form benchmarks: one executable per test file, mirroring
# the source tree (engine/contact/penalty.cpp <-> tests/contact/penalty_test.cpp).
function(quern_add_test source)
  get_filename_component(name ${source} NAME_WE)
  get_filename_component(dir ${source} DIRECTORY)
  string(REPLACE "/" "_" prefix "${dir}")
  set(target "${prefix}_${name}")
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE ${QUERN_TEST_LIBRARIES})
  target_compile_definitions(${target} PRIVATE ${QUERN_TEST_DEFINITIONS})
  if(QUERN_PCH)
    target_precompile_headers(${target} REUSE_FROM quern_test_pch)
  endif()
  # Label: the folder, or <folder>_slow for the tests the sanitizer stage leaves out
  # (QUERN_SANITIZER_SLOW). (gtest_discover_tests splits a list of labels into separate arguments,
  # so a test carries one label; the sanitizer stage picks the unit tier by the folders mirroring
  # engine/, see .ci/sanitize.)
  set(labels ${prefix})
  set(unit_tier OFF)
  if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/engine/${prefix} OR prefix STREQUAL "closed_form")
    set(unit_tier ON)
  endif()
  if(source IN_LIST QUERN_SANITIZER_SLOW)
    set(labels ${prefix}_slow)
    set(unit_tier OFF)
  endif()
  if(prefix STREQUAL "scenarios")
    # One process for the whole file: its tests share expensive runs set up once per suite.
    add_test(NAME ${target} COMMAND ${target})
    set_tests_properties(${target} PROPERTIES LABELS "${labels}" TIMEOUT 1500)
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${labels}")
  endif()
  if(unit_tier)
    set_property(GLOBAL APPEND PROPERTY QUERN_SANITIZER_SUBSET ${target})
  endif()
endfunction()

# Tests of the unit and closed-form tiers that the sanitizer stage leaves out (not in its
# sanitizer_subset): sanitized they run about 15 times slower than in Release, and these alone would
# take most of the stage's budget (concentric_spheres: 37 to 44 s in Release, some 11 min
# sanitized). They are labelled <folder>_slow (closed_form_slow); the main suite runs them.
set(QUERN_SANITIZER_SLOW closed_form/concentric_spheres_test.cpp)

file(GLOB_RECURSE QUERN_TEST_SOURCES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} *_test.cpp)
list(FILTER QUERN_TEST_SOURCES EXCLUDE REGEX "^bench/")
foreach(source ${QUERN_TEST_SOURCES})
  quern_add_test(${source})
endforeach()
# The signal handling of the command line, tested on its own.
target_sources(tools_quern_interrupt_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/quern/interrupt.cpp)
# The command-line tests run the quern binary.
foreach(t tools_quern_quern_cli_test tools_quern_compare_command_test tools_quern_rehab_command_test
          tools_quern_functional_crown_command_test
          tools_quern_sweep_command_test)
  add_dependencies(${t} quern)
endforeach()

# The plotting package (tools/plot/quern_plot): pytest over tests/tools/plot, on synthetic run,
# compare and sweep folders and on two short real runs (build/quern, QUERN_BINARY), checking the
# PNGs, what the figures show and the error handling. Needs Debian's python3 with python3-pytest,
# python3-matplotlib and python3-vtk9 (QUERN_PYTHON, found in the top-level CMakeLists.txt).
add_test(NAME tools_plot
         COMMAND ${QUERN_PYTHON} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tools/plot)
set_tests_properties(tools_plot PROPERTIES LABELS "tools" TIMEOUT 1200
                     ENVIRONMENT "QUERN_BINARY=$<TARGET_FILE:quern>")

# The Python module (build/python/quern): pytest over tests/python on short runs of the shipped
# scenarios (coarse meshes): set and edit, errors, run() in memory against `quern run`'s CSV files,
# threads, the GIL, load_run, compare and sweep.
add_test(NAME python_quern
         COMMAND ${QUERN_PYTHON} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(python_quern PROPERTIES LABELS "python" TIMEOUT 900
                     ENVIRONMENT "QUERN_BINARY=$<TARGET_FILE:quern>;QUERN_PYTHONPATH=${PROJECT_BINARY_DIR}/python;QUERN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# examples/print_shares (the public C++ API only) on the goat study, coarse and short.
add_test(NAME examples_print_shares
         COMMAND $<TARGET_FILE:print_shares> ${PROJECT_SOURCE_DIR}/scenarios/goat_grinding.yaml
                 "geometry={generator: goat_jaw, recipe: ../assets/goat/goat_jaw.yaml, recipe_overrides: {edge_mm: 1.0}}" "time.duration_s=0.08")
set_tests_properties(examples_print_shares PROPERTIES LABELS "examples" TIMEOUT 300
                     PASS_REGULAR_EXPRESSION "static_clench +t = 0\\.0400 s +LDA [0-9.]+ +RDA [0-9.]+ +LJ [0-9.]+ +RJ")

# cmake --install into a temporary prefix: the Python module imports and runs from there, and
# examples/print_shares.cpp builds against the installed headers and libraries.
add_test(NAME install_prefix
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${QUERN_PYTHON} ${CMAKE_CXX_COMPILER})
set_tests_properties(install_prefix PROPERTIES LABELS "install" TIMEOUT 600)

# quern sweep as a Slurm job array on a real single-node cluster that the script configures and
# starts (slurm-wlm and munge from .ci/deps); compared with the local run.
add_test(NAME tools_slurm_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/quern/slurm_sweep_test.sh $<TARGET_FILE:quern> ${PROJECT_SOURCE_DIR})
set_tests_properties(tools_slurm_sweep PROPERTIES LABELS "tools" TIMEOUT 900 RUN_SERIAL TRUE)

# Every source follows the committed .clang-format (clang-format from .ci/deps).
find_program(QUERN_CLANG_FORMAT NAMES clang-format clang-format-14 REQUIRED)
add_test(NAME style_clang_format
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/style/clang_format_test.sh ${QUERN_CLANG_FORMAT} ${PROJECT_SOURCE_DIR})
set_tests_properties(style_clang_format PROPERTIES LABELS "style" TIMEOUT 300)

# No engine folder includes from a later one (core, geometry, collision, model, contact, dynamics,
# analysis, io); the script first checks that it finds a planted violation.
add_test(NAME style_layer_order
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/style/layer_order_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(style_layer_order PROPERTIES LABELS "style" TIMEOUT 60)

# No function in engine/io/ longer than 80 lines: clang-tidy's readability-function-size with the
# build's compile commands (clang-tidy from .ci/deps); the script first checks that it reports a
# planted long function.
find_program(QUERN_CLANG_TIDY NAMES clang-tidy clang-tidy-14 REQUIRED)
add_test(NAME style_function_size
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/style/function_size_test.sh ${QUERN_CLANG_TIDY}
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(style_function_size PROPERTIES LABELS "style" TIMEOUT 300)

add_subdirectory(fuzz)

# What the sanitizer stage (.ci/sanitize) builds and runs:
# the unit and closed-form tests and the fuzz targets, with the engine they link; not the command
# line, the scenario studies or the benchmarks.
get_property(subset GLOBAL PROPERTY QUERN_SANITIZER_SUBSET)
add_custom_target(sanitizer_subset)
add_dependencies(sanitizer_subset ${subset})

if(QUERN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
