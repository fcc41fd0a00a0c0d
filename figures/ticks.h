#pragma once
// Axis ticks at "nice" values and their labels, printed with exactly the digits the step
// needs: every label reads back as the value it marks (a step of 2.5 prints 2.5, 5.0, 7.5,
// never the rounded 2, 5, 8).

#include <string>
#include <vector>

namespace balance::figures {

struct Tick {
  double value = 0.0;  // data units
  std::string label;   // the value as printed
};

// The smallest of 1, 2, 2.5, 5 x 10^k not below span / target (span > 0, target >= 1).
double niceStep(double span, int target);
// The decimal digits a multiple of `step` needs to be printed exactly (0 for 5, 1 for 2.5
// and 0.5, 2 for 0.25 and 0.05; at most 6).
int stepDigits(double step);
// `v` with `digits` decimals; a value within rounding of zero prints as "0" (never "-0").
std::string tickLabel(double v, int digits);
// Every multiple of niceStep(hi - lo, target) in [lo, hi], lowest first (lo < hi).
std::vector<Tick> niceTicks(double lo, double hi, int target);

}  // namespace balance::figures
