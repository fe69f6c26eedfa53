# libFuzzer targets (clang only, TRACKGYM_FUZZ=ON: every library is then
# built with coverage and ASan/UBSan). bench/fuzz.sh builds and runs them;
# corpus/ holds the seed inputs, written by fuzz_seed_corpus.
function(trackgym_fuzz_target name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  trackgym_strict_warnings(${name})
endfunction()

trackgym_fuzz_target(fuzz_messages trackgym_test_support)
trackgym_fuzz_target(fuzz_config trackgym_run)
trackgym_fuzz_target(fuzz_experience_log trackgym_replay)
trackgym_fuzz_target(fuzz_replay_checkpoint trackgym_replay)

add_executable(fuzz_seed_corpus fuzz_seed_corpus.cc)
target_link_libraries(fuzz_seed_corpus PRIVATE trackgym_test_support trackgym_run trackgym_replay)
target_link_options(fuzz_seed_corpus PRIVATE -fsanitize=fuzzer-no-link)
trackgym_strict_warnings(fuzz_seed_corpus)
