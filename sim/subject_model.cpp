#include "sim/subject_model.h"

#include <cmath>

namespace balance::sim {

double pdLaw(const SubjectModelSpec& m, const State& y, int dof) {
  double mv = 0.0;
  for (int i = 0; i < dof; ++i) {
    const double qi = std::abs(y[i]) < m.threshold[i] ? 0.0 : y[i];
    const double vi = std::abs(y[dof + i]) < m.threshold[dof + i] ? 0.0 : y[dof + i];
    mv += m.gains.P[i] * qi + m.gains.D[i] * vi;
  }
  return mv;
}

}  // namespace balance::sim
