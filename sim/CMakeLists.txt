# balance_sim: the physics and the control theory. Links Eigen only; never reads a clock,
# never does I/O.
add_library(balance_sim STATIC
  actuation.cpp
  ball_beam.cpp
  delay_kernel.cpp
  delay_line.cpp
  gains.cpp
  input_path.cpp
  lag_chain.cpp
  lagrangian.cpp
  model_code.cpp
  pendulum_cart_beam.cpp
  plant.cpp
  plant_registry.cpp
  reaction_wheel_pendulum.cpp
  servo.cpp
  simulation.cpp
  trial_runner.cpp
  stick_cart.cpp
  subject_model.cpp
  trial_config.cpp
  trial_budget.cpp
  analysis/characteristic.cpp
  analysis/multiple_root.cpp
  analysis/eigenvalues.cpp
  analysis/polynomial.cpp
  analysis/root_count.cpp
  analysis/quasi_polynomial.cpp
  analysis/spectrum.cpp
  analysis/argument_count.cpp
  analysis/line_count.cpp
  analysis/continued_spectrum.cpp
  analysis/delay_volume.cpp
  analysis/state_space.cpp
  analysis/sampled_map.cpp
  analysis/gain_axis.cpp
  analysis/dcurves.cpp
  analysis/stability_chart.cpp
  analysis/gain_search.cpp
  analysis/best_gains.cpp
  analysis/critical_delay.cpp
  analysis/digital_design.cpp
  analysis/robustness.cpp
  analysis/sweep.cpp
  analysis/polynomial_bounds.cpp
  analysis/stabilizability.cpp
  analysis/method.cpp
  analysis/ar_noise.cpp
  analysis/identify.cpp
  analysis/identify_chart.cpp
  analysis/identify_bootstrap.cpp
  analysis/identify_fit.cpp
  analysis/identify_terms.cpp
  analysis/ex_gaussian.cpp
  analysis/psychometric.cpp
  analysis/psychometric_bootstrap.cpp
  analysis/psychometric_posterior.cpp
)
target_include_directories(balance_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(balance_sim PUBLIC Eigen3::Eigen Threads::Threads)
# Bit-identical replay: no fused multiply-add contraction, no fast-math.
target_compile_options(balance_sim PRIVATE -ffp-contract=off)
balance_warnings(balance_sim)
