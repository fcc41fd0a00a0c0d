# tests/sim: the plants, the parts of the input path, the closed loop and the determinism hash,
# one executable (tests/CMakeLists.txt). One source per line.
balance_test(sim_test
  SOURCES
    ball_beam_test.cpp
    pendulum_cart_beam_test.cpp
    stick_cart_test.cpp
    reaction_wheel_pendulum_test.cpp
    delay_line_test.cpp
    lag_chain_test.cpp
    input_path_test.cpp
    shown_at_test.cpp
    naming_test.cpp
    characteristic_test.cpp
    closed_loop_test.cpp
    subject_model_test.cpp
    trial_runner_test.cpp
    trial_budget_test.cpp
    determinism_test.cpp
    report_rate_test.cpp
    servo_test.cpp
  LIBS
    balance_sim
    balance_data
)
add_subdirectory(analysis)
