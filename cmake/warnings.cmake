# armrehab_set_warnings(<target>): strict warnings for the project's own code.
# Third-party headers (Qt, VTK, Eigen) come in as SYSTEM includes through their
# imported targets, so these flags apply to our code only.
function(armrehab_set_warnings target)
  target_compile_options(${target} PRIVATE
    -Wall            # the usual suspects
    -Wextra          # unused parameters, sign comparisons, ...
    -Wpedantic       # no GNU extensions: the code must build with clang too
    -Wshadow         # a shadowed name in numerical code is a bug waiting to happen
    -Wnon-virtual-dtor
    -Wold-style-cast # casts must be visible and named
    -Wcast-align
    -Woverloaded-virtual
    -Wnull-dereference
    -Wdouble-promotion # float sensor data silently promoted hides precision bugs
    -Wformat=2
    -Wimplicit-fallthrough)
  # GCC 12 at -O2/-O3 reports false positives inside libstdc++ (std::string,
  # std::copy/memmove of byte vectors): -Wrestrict (GCC bug 105329),
  # -Warray-bounds, -Wstringop-overflow/-overread (bugs 107852, 106199), fixed in 13.
  # They fire in inlined library code, not ours; the asan preset checks bounds
  # at run time instead.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict -Wno-array-bounds -Wno-stringop-overflow -Wno-stringop-overread)
  endif()
  # With the sanitizers' instrumentation GCC's flow analysis reports
  # -Wmaybe-uninitialized inside libstdc++'s std::regex and std::function
  # (GCC documents that -fsanitize=address may cause false positives of this
  # warning); the dev and release builds keep it.
  if(ARMREHAB_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
  if(ARMREHAB_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
