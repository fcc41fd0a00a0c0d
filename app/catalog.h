#pragma once
// The catalogue of plants, actuation schemes, parameters and gains (with units and
// defaults), generated from sim/ so --help can never disagree with the code.

#include <string>

namespace balance::app {

std::string modelCatalog();

}  // namespace balance::app
