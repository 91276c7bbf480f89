# make_submission.cmake on the reference and on changed copies of it (a ctest test):
#   cmake -DREFERENCE=solution/exercise_04.cpp -DMAKER=make_submission.cmake -DSCRATCH=dir -P make_submission_test.cmake
# A block is put in place of its function and nothing else changes; a function the reference
# does not define, defines twice or names only in a comment stops the maker, which names the
# block file and the function and writes nothing.
file(REMOVE_RECURSE "${SCRATCH}")
file(MAKE_DIRECTORY "${SCRATCH}")
set(header "// SUBMISSION: fault\n// TASK: 1b\n// LOSES: 1\n// CHECK: none\n// WHAT: a test\n")
set(filter_block "// REPLACES: Image::filter
Image Image::filter(const std::vector<float>& kernel, int kernel_size, WrapMode wrap_mode) const
{
    (void)kernel;
    (void)kernel_size;
    (void)wrap_mode;
    return Image(width(), height()); // \"}\" and '{' are not braces
}
")

# Runs the maker on REFERENCE_FILE and the blocks TEXT; sets `status`, `errors` and `output`
# (the made file's text, empty when none was written).
function(make reference_file text)
  file(WRITE "${SCRATCH}/case.mistake.cpp" "${text}")
  file(REMOVE "${SCRATCH}/case.cpp")
  execute_process(
    COMMAND ${CMAKE_COMMAND} -DREFERENCE=${reference_file} -DBLOCKS=${SCRATCH}/case.mistake.cpp
            -DOUTPUT=${SCRATCH}/case.cpp -P ${MAKER}
    RESULT_VARIABLE result ERROR_VARIABLE messages)
  set(status ${result} PARENT_SCOPE)
  string(REGEX REPLACE "[ \n]+" " " messages "${messages}")
  set(errors "${messages}" PARENT_SCOPE)
  set(made "")
  if(EXISTS "${SCRATCH}/case.cpp")
    file(READ "${SCRATCH}/case.cpp" made)
  endif()
  set(output "${made}" PARENT_SCOPE)
endfunction()

function(expect_failure what pattern)
  if(status EQUAL 0 OR NOT output STREQUAL "")
    message(FATAL_ERROR "${what}: the maker succeeded (status ${status}) or wrote a file")
  endif()
  if(NOT errors MATCHES "${pattern}")
    message(FATAL_ERROR "${what}: the maker's message does not match \"${pattern}\":\n${errors}")
  endif()
  message(STATUS "${what}: fails as it should")
endfunction()

file(READ "${REFERENCE}" reference)

# 1. A block in place: the header first, the new definition instead of the old, the rest kept.
make("${REFERENCE}" "${header}\n${filter_block}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the maker failed on a good block:\n${errors}")
endif()
string(FIND "${output}" "${header}\n// Exercise sheet 4" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "the made file does not start with the header and a blank line:\n${output}")
endif()
foreach(gone "// BEGIN SOLUTION" "// END SOLUTION" "// SKELETON:" "Instructors: this is the reference"
        "getPixel(x + i - r, y + j - r, wrap_mode)")
  string(FIND "${output}" "${gone}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "the made file still holds \"${gone}\"")
  endif()
endforeach()
foreach(kept "return Image(width(), height()); // \"}\" and '{' are not braces\n}\n\n// Task 1c:"
        "Image Image::filter_separable(" "horizontal.getPixel(x, y + j - r, wrap_mode)" "std::nth_element(")
  string(FIND "${output}" "${kept}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the made file lacks \"${kept}\"")
  endif()
endforeach()
message(STATUS "a block takes the place of its function")

# 2. A function the reference does not define.
make("${REFERENCE}" "${header}\n// REPLACES: Image::sharpen\nImage Image::sharpen() const\n{\n    return *this;\n}\n")
expect_failure("a function the reference lacks" "case.mistake.cpp: Image::sharpen .* is not defined in")

# 3. A function the reference defines twice.
string(REGEX MATCH "\nImage Image::filter\\([^\n]*\n{\n([^}\n][^\n]*\n|\n)*}\n" filter_definition "${reference}")
string(LENGTH "${filter_definition}" length)
if(length LESS 100 OR length GREATER 2000)
  message(FATAL_ERROR "Image::filter not found in ${REFERENCE} by this test (${length} characters)")
endif()
file(WRITE "${SCRATCH}/twice.cpp" "${reference}\n${filter_definition}")
make("${SCRATCH}/twice.cpp" "${header}\n${filter_block}")
expect_failure("a function defined twice" "case.mistake.cpp: Image::filter .* is defined 2 times in .*twice.cpp")

# 4. A function the reference names only in comments and calls.
string(REPLACE "\nImage Image::filter(" "\n// Image Image::filter(" commented "${reference}")
file(WRITE "${SCRATCH}/commented.cpp" "${commented}")
make("${SCRATCH}/commented.cpp" "${header}\n${filter_block}")
expect_failure("a function only in a comment" "case.mistake.cpp: Image::filter .* is not defined in .*commented.cpp")

# 5. A block that names one function and defines another.
string(REPLACE "REPLACES: Image::filter" "REPLACES: Image::filter_separable" mislabelled "${filter_block}")
make("${REFERENCE}" "${header}\n${mislabelled}")
expect_failure("a block that defines another function" "does not define Image::filter_separable")
