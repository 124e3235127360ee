# Fuzz harnesses (docs/reliability.md): each defines LLVMFuzzerTestOneInput.
# With -DUBOT_FUZZ=ON (clang) they link libFuzzer and are run by hand;
# otherwise each is linked with replay_main.cpp and ctest replays its
# committed corpus, corpus/<name>/.
set(UBOT_FUZZ_HARNESSES configuration module_file run_files numbers)
foreach(h IN LISTS UBOT_FUZZ_HARNESSES)
  set(target fuzz_${h})
  add_executable(${target} fuzz_${h}.cpp)
  target_link_libraries(${target} PRIVATE ubot_robots ubot_search)
  if(h STREQUAL "numbers")
    target_sources(${target} PRIVATE "${PROJECT_SOURCE_DIR}/tools/arguments.cpp")
  endif()
  if(UBOT_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${target} PRIVATE replay_main.cpp)
    add_test(NAME FuzzCorpus.${h} COMMAND ${target} "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h}")
    set_tests_properties(FuzzCorpus.${h} PROPERTIES LABELS quick)
    add_dependencies(quick_tests ${target})
  endif()
endforeach()
# Writes the run-files seeds (states, tables of a few short runs) into a folder.
add_executable(fuzz_make_run_seeds make_run_seeds.cpp)
target_link_libraries(fuzz_make_run_seeds PRIVATE ubot_search)
