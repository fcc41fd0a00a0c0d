# The stability-analysis engine (sim/analysis), one executable (tests/CMakeLists.txt), one
# source per line.
# The whole stabilizability table (critical-delay bisections on large collocation
# eigenproblems) takes ~50 s in Release and 75 s (ball/stick/wheel) and 334-520 s
# (pendulum-cart) under ASan/UBSan on this machine: those two cases are the slow suite
# (`ctest -L slow`, run by .ci/run), with their own timeout; the default suite computes a
# few rows of it (stabilizability_test.cpp).
balance_test(sim_analysis_test
  SOURCES
    quasi_polynomial_test.cpp
    spectrum_test.cpp
    argument_count_test.cpp
    state_space_test.cpp
    sampled_map_test.cpp
    dcurves_test.cpp
    stability_chart_test.cpp
    chart_continuation_test.cpp
    critical_delay_test.cpp
    digital_design_test.cpp
    sweep_test.cpp
    stabilizability_test.cpp
    identify_test.cpp
    identify_chart_test.cpp
    psychometric_test.cpp
    ex_gaussian_test.cpp
  LIBS
    balance_sim
    balance_app  # app/paper_claims: the papers' claims beside the table
  SLOW Stabilizability.BallStickAndWheelAgreeWithTheMechanics:Stabilizability.PendulumCartAgreesWithTheMechanics
  SLOW_TIMEOUT 1800
)
