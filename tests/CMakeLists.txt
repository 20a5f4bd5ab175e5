# Unit tests: tests/test_<module>[_<topic>].c links module <module> and its dependencies
# (plus modules named in a "// modules: a b" line of the test).
# Exit code 77 means skipped (a reference or shared data file is absent).
# Models the tests compile (src/dyn/compile.c) go to a cache in the build tree, not ~/.cache.
set(SQ_TEST_MODEL_CACHE ${CMAKE_CURRENT_BINARY_DIR}/model-cache)
# Under SQUEAL_SANITIZE: leaks are errors, with tests/lsan.supp for the libraries' own caches.
set(SQ_SAN_ENV "")
if(SQUEAL_SANITIZE)
  set(SQ_SAN_ENV ";ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1;LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()
file(GLOB SQ_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(src ${SQ_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX MATCH "^test_([a-z]+)" _ ${name})
  set(mod ${CMAKE_MATCH_1})
  file(STRINGS ${src} first REGEX "^// modules: " LIMIT_COUNT 1)
  set(extra "")
  if(first MATCHES "modules: ([a-z ]+)")
    string(REPLACE " " ";" extra "${CMAKE_MATCH_1}")
  endif()
  add_executable(${name} ${src})
  sq_link_modules(${name} ${mod} ${extra})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77
    ENVIRONMENT "SQ_SOURCE_DIR=${PROJECT_SOURCE_DIR};SQ_SHARED_DIR=${PROJECT_SOURCE_DIR}/../shared;OMP_NUM_THREADS=2;SQUEAL_CACHE_DIR=${SQ_TEST_MODEL_CACHE}${SQ_SAN_ENV}")
endforeach()

# Command-line answer tests: tests/cli/<name>.sh run the built squeal (and squeal-mpi).
set(SQ_MPI_TOOL "")
if(TARGET squeal_mpi)
  set(SQ_MPI_TOOL "$<TARGET_FILE:squeal_mpi>")
endif()
file(GLOB SQ_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(src ${SQ_CLI_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${src})
  set_tests_properties(cli_${name} PROPERTIES SKIP_RETURN_CODE 77
    ENVIRONMENT "SQUEAL=$<TARGET_FILE:squeal_cli>;SQUEAL_MPI=${SQ_MPI_TOOL};SQ_SOURCE_DIR=${PROJECT_SOURCE_DIR};SQ_SHARED_DIR=${PROJECT_SOURCE_DIR}/../shared;SQ_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/cli-tmp/${name};OMP_NUM_THREADS=2;SQUEAL_CACHE_DIR=${SQ_TEST_MODEL_CACHE}${SQ_SAN_ENV}")
endforeach()

# Under sanitizers: a program built without them cannot load the instrumented libsqueal.so
# (install_pkgconfig), and Open MPI's plugins, unloaded at exit, leave leaks LeakSanitizer cannot
# attribute (dyn_sweep_mpi keeps AddressSanitizer's other checks).
if(SQUEAL_SANITIZE)
  set_tests_properties(cli_install_pkgconfig PROPERTIES DISABLED TRUE)
  if(TEST cli_dyn_sweep_mpi)
    get_test_property(cli_dyn_sweep_mpi ENVIRONMENT mpi_env)
    string(REPLACE "detect_leaks=1" "detect_leaks=0" mpi_env "${mpi_env}")
    set_tests_properties(cli_dyn_sweep_mpi PROPERTIES ENVIRONMENT "${mpi_env}")
  endif()
endif()

# Failing-allocator tests (test_*_alloc, test_*_write) also run under valgrind, which fails on
# any leak.
find_program(VALGRIND valgrind)
if(VALGRIND AND NOT SQUEAL_SANITIZE)
  foreach(src ${SQ_UNIT_TESTS})
    get_filename_component(name ${src} NAME_WE)
    if(name MATCHES "_(alloc|write)$")
      add_test(NAME memcheck_${name} COMMAND ${VALGRIND} --quiet --leak-check=full
        --errors-for-leak-kinds=definite,indirect --error-exitcode=1
        --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/valgrind.supp $<TARGET_FILE:${name}>)
    endif()
  endforeach()
endif()

# Fuzz targets (tests/fuzz/fuzz_*.c, libFuzzer): with -DSQUEAL_FUZZ=ON and clang, each is built
# and ctest runs it for a short smoke run on its seed corpus (tests/fuzz/corpus/<target>);
# long runs are by hand (docs/testing.md).
if(SQUEAL_FUZZ)
  file(GLOB SQ_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_*.c)
  foreach(src ${SQ_FUZZ_TARGETS})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    sq_link_modules(${name} ${SQ_ALL_MODULES})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${name})
    add_test(NAME smoke_${name} COMMAND ${name} -max_total_time=${SQUEAL_FUZZ_SECONDS}
      -rss_limit_mb=2048 -timeout=10 ${corpus})
    set_tests_properties(smoke_${name} PROPERTIES
      ENVIRONMENT "OMP_NUM_THREADS=1;SQUEAL_CACHE_DIR=${SQ_TEST_MODEL_CACHE}${SQ_SAN_ENV}")
  endforeach()
endif()
