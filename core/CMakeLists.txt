# core: the reconstruction science. STL and Eigen only — no Qt, VTK or SQL.
# Nothing here may link anything else; tests/layering checks it.
# Each module lists its own sources in <module>/CMakeLists.txt (target_sources).
configure_file(version.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.h" @ONLY)

add_library(armrehab_core STATIC
  version.cpp
)
add_library(ArmRehab::core ALIAS armrehab_core)
target_include_directories(armrehab_core PUBLIC
  "${PROJECT_SOURCE_DIR}"
  "${CMAKE_CURRENT_BINARY_DIR}/generated")
target_link_libraries(armrehab_core PUBLIC Eigen3::Eigen)
target_compile_features(armrehab_core PUBLIC cxx_std_20)
set_target_properties(armrehab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
armrehab_set_warnings(armrehab_core)

add_subdirectory(io)
add_subdirectory(kinematics)
add_subdirectory(orientation)
add_subdirectory(session)
add_subdirectory(simulation)
add_subdirectory(reconstruction)
add_subdirectory(analysis)
add_subdirectory(export)
