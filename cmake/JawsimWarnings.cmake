# jawsim_warnings: warning flags for project code only (dependencies are SYSTEM includes).
add_library(jawsim_warnings INTERFACE)
target_compile_options(jawsim_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor>
  $<$<AND:$<CXX_COMPILER_ID:GNU,Clang>,$<BOOL:${JAWSIM_WERROR}>>:-Werror>)
install(TARGETS jawsim_warnings EXPORT jawsim-targets)
