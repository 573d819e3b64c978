# The verification layer: catalogue, measures, checks and the verify command.
add_library(particula_verify STATIC
  verify/run_output.cpp
  verify/measure_support.cpp
  verify/measures.cpp
  verify/measures_fluid.cpp
  verify/measures_dam_break.cpp
  verify/measures_couette.cpp
  verify/measures_bodies.cpp
  verify/catalogue.cpp
  verify/verifier.cpp
  verify/verify_command.cpp
)
target_include_directories(particula_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CLI11_INCLUDE_DIR})
target_link_libraries(particula_verify PUBLIC particula_solver particula_analytic)
target_compile_definitions(particula_verify PRIVATE PARTICULA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_subdirectory(tests)
