# Analytic reference solutions for the verification catalogue, and their unit tests.
# Used from the top-level CMakeLists (which finds the packages); the guarded find_package calls
# let this directory also be built on its own through add_subdirectory.

if(NOT TARGET GSL::gsl)
  find_package(GSL REQUIRED)
endif()
if(NOT TARGET Boost::unit_test_framework)
  find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
endif()

add_library(particula_analytic STATIC
  hydrostatic.cpp
  taylor_couette.cpp
  archimedes.cpp
  free_fall.cpp)
# Users include "analytic/<name>.hpp".
target_include_directories(particula_analytic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_features(particula_analytic PUBLIC cxx_std_20)
target_link_libraries(particula_analytic PUBLIC GSL::gsl)

# Cited reference tables (reference/taylor_couette/*.csv) read by the tests.
# PROJECT_SOURCE_DIR is the top-level Particula checkout when built from there.
set(PARTICULA_REFERENCE_DIR "${PROJECT_SOURCE_DIR}/reference"
  CACHE PATH "Directory holding the cited reference tables (reference/)")

add_executable(test_analytic
  test_main.cpp
  test_hydrostatic.cpp
  test_taylor_couette.cpp
  test_taylor_couette_series.cpp
  test_archimedes.cpp
  test_free_fall.cpp)
target_compile_definitions(test_analytic PRIVATE
  BOOST_TEST_DYN_LINK
  PARTICULA_REFERENCE_DIR="${PARTICULA_REFERENCE_DIR}")
target_link_libraries(test_analytic PRIVATE particula_analytic Boost::unit_test_framework)

add_test(NAME unit.analytic COMMAND test_analytic)
set_tests_properties(unit.analytic PROPERTIES LABELS unit)
