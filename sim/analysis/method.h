#pragma once
// What decided an analysis result, and a critical-delay scan's verdict, as values: control
// flow tests these, and their names are the text the CLI prints ("maximal multiplicity").

#include <string>

namespace balance::sim {

enum class Method {
  None,                   // nothing decided (a scan that found no critical period)
  AnySpectrum,            // without delay the gains span every lower coefficient
  GaussLucas,             // proof: the roots of P0^(m) bound every gain set
  GaussLucasMultipliers,  // the same proof on the sampled-data map's multipliers
  HurwitzSign,            // proof: Routh's necessary condition (one sign) fails
  MaximalMultiplicity,    // the verified maximal-multiplicity optimum
  NumericalSearch,        // the best a search found (an upper bound on the optimum)
};

// "", "any spectrum", "Gauss-Lucas", "Gauss-Lucas (multipliers)", "Hurwitz sign",
// "maximal multiplicity", "numerical search".
std::string methodName(Method m);

enum class DelayVerdict {
  Critical,      // stabilizable below tau_crit, not above
  AlwaysStable,  // a stable gain set at every scanned delay (delay-independent stabilizability)
  NeverStable,   // no stable gain set found at any scanned delay
};

std::string verdictName(DelayVerdict v);

}  // namespace balance::sim
