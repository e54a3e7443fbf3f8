# Fuzz targets: one per reader of user input, each tests/fuzz/<name>_fuzz.cpp defining
# LLVMFuzzerTestOneInput, with a seed corpus that make_corpus writes at test time into
# build/tests/fuzz/corpus/<name>/ (shipped scenarios, small generated meshes, a short run's files).
#
#   every build:       fuzz_<name>_replay runs the seeds and the saved inputs of every crash found
#                      (tests/fuzz/regressions/<name>/) once: the crashes' regression tests.
#   -DQUERN_FUZZ=ON:   (clang) the targets are libFuzzer binaries, and fuzz_<name>_smoke fuzzes
#                      each for QUERN_FUZZ_SECONDS, failing on any crash, sanitizer report,
#                      exception other than InputError, or input taking over 10 s.
#
# Adding a target (a muscle or motion table reader, say) is one line at the end of this file.

set(QUERN_FUZZ_SECONDS 60 CACHE STRING "How long each fuzz target's smoke test fuzzes (s)")
set(QUERN_FUZZ_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/corpus)
# Leaks that are Assimp's own on malformed meshes (lsan.supp says which) do not fail a fuzz test.
set(lsan LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp)

add_executable(fuzz_make_corpus make_corpus.cpp)
target_link_libraries(fuzz_make_corpus PRIVATE quern_engine quern_warnings quern_sanitize)
target_compile_definitions(fuzz_make_corpus PRIVATE QUERN_SHARED_DIR="${QUERN_SHARED_DIR}")
add_test(NAME fuzz_corpus COMMAND fuzz_make_corpus ${QUERN_FUZZ_CORPUS})
set_tests_properties(fuzz_corpus PROPERTIES LABELS "fuzz" FIXTURES_SETUP fuzz_corpus TIMEOUT 120)
set_property(GLOBAL APPEND PROPERTY QUERN_SANITIZER_SUBSET fuzz_make_corpus)

function(quern_add_fuzz_target name)
  set(target fuzz_${name})
  if(QUERN_FUZZ)
    add_executable(${target} ${name}_fuzz.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${name}_fuzz.cpp replay_main.cpp)
  endif()
  target_link_libraries(${target} PRIVATE quern_engine quern_warnings quern_sanitize)
  set(seeds ${QUERN_FUZZ_CORPUS}/${name})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  file(MAKE_DIRECTORY ${regressions})
  # -runs=0: libFuzzer runs every input of the folders once and stops.
  add_test(NAME ${target}_replay COMMAND ${target} -runs=0 ${regressions} ${seeds})
  set_tests_properties(${target}_replay PROPERTIES LABELS "fuzz" FIXTURES_REQUIRED fuzz_corpus
                                                   TIMEOUT 300 ENVIRONMENT "${lsan}")
  if(QUERN_FUZZ)
    # Fuzzing grows a working corpus of its own in the build tree, seeded from the seeds.
    set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
    file(MAKE_DIRECTORY ${work})
    # -seed=1: CI runs the same mutations every time (a run that passed passes again on this
    # machine; a faster one goes further), so the stage does not fail at random; finding new
    # inputs is the long run's business (README, Sanitizers and fuzzing).
    add_test(NAME ${target}_smoke
             COMMAND ${target} -max_total_time=${QUERN_FUZZ_SECONDS} -seed=1 -timeout=10 -rss_limit_mb=2048
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}- -print_final_stats=1
                     ${work} ${seeds} ${regressions})
    math(EXPR limit "${QUERN_FUZZ_SECONDS} + 240")
    set_tests_properties(${target}_smoke PROPERTIES LABELS "fuzz_smoke" FIXTURES_REQUIRED fuzz_corpus
                                                    TIMEOUT ${limit} ENVIRONMENT "${lsan}")
  endif()
  set_property(GLOBAL APPEND PROPERTY QUERN_SANITIZER_SUBSET ${target})
endfunction()

quern_add_fuzz_target(scenario_yaml)  # engine/io/scenario: a scenario file and its base chain
quern_add_fuzz_target(mesh_stl)       # engine/io/mesh_io and the checks of a part's mesh
quern_add_fuzz_target(mesh_obj)
quern_add_fuzz_target(mesh_ply)
quern_add_fuzz_target(csv_table)      # engine/io/csv_table
quern_add_fuzz_target(run_folder)     # engine/io/run_folder: summary.json and resultants.csv
quern_add_fuzz_target(muscle_table)         # engine/io/muscle_table and attachMuscles
quern_add_fuzz_target(excitation_table)     # engine/io/excitation_table
quern_add_fuzz_target(landmark_trajectory)  # engine/io/landmark_trajectory_file
