#pragma once
// A protocol with three problems at known places, for the tests that show them to a user:
// `check` on the command line (tests/app/check_cli_test.cpp) and the set-up screen
// (tests/ui/launcher_test.cpp).

namespace balance::testing {

inline constexpr const char* kBadProtocol =
    "[study]\n"
    "name = \"bad\"\n"
    "version = \"1\"\n"
    "[defaults]\n"
    "plant = \"stick-cart\"\n"
    "actuation = \"force\"\n"
    "visual_delay = -0.5\n"             // 7:16 out of range
    "model.gains = { P = 1, Q = 2 }\n"  // 8:24 no gain Q
    "[[blocks]]\n"
    "ordr = \"shuffled\"\n";  // 10:1 unknown key

}  // namespace balance::testing
