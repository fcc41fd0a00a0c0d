balance_test(sim_plants_test SOURCES ball_beam_test.cpp pendulum_cart_beam_test.cpp
             stick_cart_test.cpp reaction_wheel_pendulum_test.cpp LIBS balance_sim)
balance_test(sim_parts_test SOURCES delay_line_test.cpp lag_chain_test.cpp input_path_test.cpp
             shown_at_test.cpp
             naming_test.cpp LIBS balance_sim)
balance_test(sim_characteristic_test SOURCES characteristic_test.cpp LIBS balance_sim)
balance_test(sim_closed_loop_test SOURCES closed_loop_test.cpp LIBS balance_sim)
balance_test(sim_determinism_test SOURCES determinism_test.cpp LIBS balance_sim balance_data)
add_subdirectory(analysis)
