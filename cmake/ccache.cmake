# Use ccache when the machine has it: CI and developers rebuild the same
# translation units again and again.
find_program(ARMREHAB_CCACHE ccache)
if(ARMREHAB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER "${ARMREHAB_CCACHE}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${ARMREHAB_CCACHE}")
  message(STATUS "ccache: ${ARMREHAB_CCACHE}")
endif()
