# Warning flags live on an interface target so that projects embedding cglib keep their own.
# CGLIB_WARNINGS_AS_ERRORS (on in CI) makes them errors, for the project's own code only.
include_guard(GLOBAL)
option(CGLIB_WARNINGS_AS_ERRORS "Treat warnings in cglib's own code as errors" OFF)
add_library(cglib_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(cglib_warnings INTERFACE -Wall -Wextra -Wpedantic
                         $<$<BOOL:${CGLIB_WARNINGS_AS_ERRORS}>:-Werror>)
elseif(MSVC)
  target_compile_options(cglib_warnings INTERFACE /W4 $<$<BOOL:${CGLIB_WARNINGS_AS_ERRORS}>:/WX>)
endif()
