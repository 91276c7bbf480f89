# Helpers of the grader's batch tests (cmake -P scripts in this folder).

# Runs GRADE with the given arguments; fails with its standard error unless it exits with
# EXPECT (default 0). Sets ${prefix}_stderr.
function(run_grade prefix)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "EXPECT" "ARGS")
  if(NOT DEFINED arg_EXPECT)
    set(arg_EXPECT 0)
  endif()
  execute_process(COMMAND "${GRADE}" ${arg_ARGS} OUTPUT_FILE "${OUT}/${prefix}.md" ERROR_VARIABLE errors
                  RESULT_VARIABLE status)
  if(NOT status EQUAL arg_EXPECT)
    message(FATAL_ERROR "grade ${arg_ARGS}\nexited with ${status}, not ${arg_EXPECT}:\n${errors}")
  endif()
  set(${prefix}_stderr "${errors}" PARENT_SCOPE)
endfunction()

# Fails unless the two files are byte for byte the same, showing how they differ.
function(require_same_bytes expected actual what)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${expected}" "${actual}" RESULT_VARIABLE differ)
  if(differ)
    execute_process(COMMAND diff -u "${expected}" "${actual}" OUTPUT_VARIABLE difference)
    message(FATAL_ERROR "${what}: ${actual} differs from ${expected}:\n${difference}")
  endif()
endfunction()

# Sets `out` to how often `needle` occurs in `text`.
function(count_occurrences out text needle)
  string(LENGTH "${text}" before)
  string(REPLACE "${needle}" "" rest "${text}")
  string(LENGTH "${rest}" after)
  string(LENGTH "${needle}" length)
  math(EXPR n "(${before} - ${after}) / ${length}")
  set(${out} ${n} PARENT_SCOPE)
endfunction()
