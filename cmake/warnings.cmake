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
  # GCC 12 reports -Wrestrict false positives inside libstdc++'s std::string
  # at -O2/-O3 (GCC bug 105329, fixed in 13): not our code, so off for it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(ARMREHAB_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
