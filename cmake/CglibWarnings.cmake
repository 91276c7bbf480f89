# Warning flags live on an interface target so that projects embedding cglib keep their own.
include_guard(GLOBAL)
add_library(cglib_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(cglib_warnings INTERFACE -Wall -Wextra -Wpedantic)
elseif(MSVC)
  target_compile_options(cglib_warnings INTERFACE /W4)
endif()
