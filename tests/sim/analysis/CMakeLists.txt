# The stability-analysis engine (sim/analysis), one executable per file group.
balance_test(sim_analysis_roots_test SOURCES quasi_polynomial_test.cpp spectrum_test.cpp
             argument_count_test.cpp LIBS balance_sim)
balance_test(sim_analysis_state_space_test SOURCES state_space_test.cpp sampled_map_test.cpp
             LIBS balance_sim)
balance_test(sim_analysis_chart_test SOURCES dcurves_test.cpp stability_chart_test.cpp LIBS balance_sim)
balance_test(sim_analysis_critical_test SOURCES critical_delay_test.cpp LIBS balance_sim)
balance_test(sim_analysis_digital_test SOURCES digital_design_test.cpp sweep_test.cpp LIBS balance_sim)
# The whole table (critical-delay bisections on large collocation eigenproblems) takes ~50 s
# in Release and 75 s (ball/stick/wheel) and 334-520 s (pendulum-cart) under ASan/UBSan on
# this machine: close to ctest's 600 s, and the longest cases of the suite (started first).
balance_test(sim_analysis_stabilizability_test SOURCES stabilizability_test.cpp LIBS balance_sim
             TIMEOUT 1800 COST 400)
# Subject identification on synthetic trials (a few seeds; the full table is
# tests/bench/identify_validation.cpp).
balance_test(sim_analysis_identify_test SOURCES identify_test.cpp LIBS balance_sim)
