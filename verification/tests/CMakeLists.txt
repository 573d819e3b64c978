# Unit tests (Boost.Test), one executable per topic, each registered with ctest under label `unit`.
set(PARTICULA_UNIT_TESTS
  test_kernels
  test_neighbours
  test_equation_of_state
  test_conservation
  test_rigid_body
  test_determinism
  test_case_errors
  test_serve_messages
  test_blow_up
  test_initial_state
  test_compare_findings
  test_oscillation_fit
  test_catalogue_checks
  test_solid_viscosity
  test_case_keys
  test_viscosity_model
  test_full_stress_pair_terms
  test_static_film
)
foreach(t ${PARTICULA_UNIT_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE particula_solver Boost::unit_test_framework)
  target_compile_definitions(${t} PRIVATE BOOST_TEST_DYN_LINK
    PARTICULA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_test(NAME unit.${t} COMMAND ${t})
  set_tests_properties(unit.${t} PROPERTIES LABELS unit)
endforeach()
# The live viewer's message validator, HTTP rules and frame encoder (programs/serve).
if(TARGET test_serve_messages)
  target_link_libraries(test_serve_messages PRIVATE particula_serve)
endif()
# The comparison's written conclusion (verification/report).
if(TARGET test_compare_findings)
  target_link_libraries(test_compare_findings PRIVATE particula_report)
endif()
# The centre of a decaying oscillation (verification/verify).
if(TARGET test_oscillation_fit)
  target_link_libraries(test_oscillation_fit PRIVATE particula_verify)
endif()
# A case file's checks as the verifier reads them (verification/verify/catalogue.cpp).
if(TARGET test_catalogue_checks)
  target_link_libraries(test_catalogue_checks PRIVATE particula_verify)
endif()
# Crash-safe output (label `reliability`, run by scripts/test's second ctest line): SIGKILL at
# random moments, SIGTERM/SIGINT, a full disk; needs h5dump/h5diff (hdf5-tools).
particula_script_test(reliability.sigkill test-sigkill reliability 300 sigkill_test 6)
particula_script_test(reliability.user_safety test-user-safety reliability 300 user_safety_test)
# The local pool (verify --jobs, what scripts/verify uses) against a sequential verify.
particula_script_test(reliability.pool test-pool reliability 300 pool_test)
# A one-node Slurm cluster on this machine (installs and starts daemons): not in CI.
particula_script_test(cluster.slurm test-slurm cluster 1800 slurm_test)
