# The solver library: particles, kernels, physics models, neighbour search, rigid bodies, case
# files, scene building, the step, I/O and the run loop. It includes nothing of the programs
# (programs/) nor of the verification (verification/).
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp @ONLY)
set(PARTICULA_REVISION_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/revision.cpp)
add_custom_target(particula_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${PARTICULA_REVISION_CPP} -P ${CMAKE_SOURCE_DIR}/cmake/revision.cmake
  BYPRODUCTS ${PARTICULA_REVISION_CPP}
  COMMENT "git revision")

add_library(particula_solver STATIC
  case/case_parser.cpp
  case/case_keys.cpp
  case/toml_reader.cpp
  scene/geometry.cpp
  scene/build_scene.cpp
  scene/scene_checks.cpp
  neighbours/cell_list.cpp
  neighbours/pair_scan.cpp
  neighbours/pair_scan_avx512.cpp
  bodies/rigid_motion.cpp
  bodies/insert_body.cpp
  physics/adami2012_walls.cpp
  physics/spring_dashpot_contact.cpp
  physics/static_film_contact.cpp
  sim/models.cpp
  sim/evaluate.cpp
  sim/full_stress_pair_terms_avx512.cpp
  sim/simulation.cpp
  sim/stability.cpp
  io/atomic_file.cpp
  io/h5.cpp
  io/snapshot.cpp
  io/series.cpp
  io/csv.cpp
  io/checkpoint.cpp
  run/runner.cpp
  run/thread_tuner.cpp
  ${PARTICULA_REVISION_CPP}
)
add_dependencies(particula_solver particula_revision)
# The pair scan's loops and the AVX-512 pair terms: no fused multiply-add (the AVX-512 versions are
# chosen at run time), so that their sums round alike on every machine (neighbours/pair_scan.hpp,
# sim/full_stress_pair_terms.hpp).
set_source_files_properties(neighbours/pair_scan.cpp neighbours/pair_scan_avx512.cpp sim/full_stress_pair_terms_avx512.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
target_include_directories(particula_solver PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated ${TOML11_INCLUDE_DIR} ${HDF5_INCLUDE_DIRS})
target_link_libraries(particula_solver PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ${HDF5_C_LIBRARIES} nlohmann_json::nlohmann_json)
target_compile_definitions(particula_solver PUBLIC ${HDF5_DEFINITIONS})

