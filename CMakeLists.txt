# SPDX-License-Identifier: GPL-3.0-or-later
# ArmRehab — top level: options, dependencies, subdirectories only.
cmake_minimum_required(VERSION 3.25)

# C is required: Debian's VTK 9.1 config pulls VTK::mpi, whose interface needs
# MPI::MPI_C (see docs/architecture.md, "Build").
project(ArmRehab
  VERSION 0.1.0
  DESCRIPTION "Robot-aided upper-limb rehabilitation with live arm reconstruction"
  HOMEPAGE_URL "https://armrehab.invalid"
  LANGUAGES C CXX)

option(ARMREHAB_BUILD_TESTS "Build the test suites" ON)
option(ARMREHAB_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(ARMREHAB_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)
option(ARMREHAB_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(ccache)
include(warnings)
include(sanitizers)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# --- dependencies (Debian 12 packages only; scripts/install-deps.sh) ---------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Qt6 6.4 REQUIRED COMPONENTS
  Core Gui Widgets Charts Sql OpenGL OpenGLWidgets PrintSupport
  Network Bluetooth SerialPort Multimedia LinguistTools Test)
# Always an explicit component list: without one VTK's config enables every
# module, GUISupportQt (built for Qt 5) included.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonTransforms FiltersSources FiltersCore
  RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType
  InteractionStyle IOImage)

qt_standard_project_setup()
set(CMAKE_AUTOMOC OFF)   # enabled per Qt target, never for core
# Every project library is static and the rest comes from /usr/lib: installed
# binaries carry no RPATH (qt_standard_project_setup would add $ORIGIN/../lib,
# which Debian's policy and lintian refuse).
set(CMAKE_SKIP_INSTALL_RPATH ON)

add_subdirectory(core)
add_subdirectory(devices)
add_subdirectory(db)
add_subdirectory(ui)
add_subdirectory(app)

if(ARMREHAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

add_subdirectory(packaging)
