#pragma once
// A valid value of a config key that differs from `v` (test helper): the next
// choice, the negated switch, a number moved within the key's limits.
#include <vector>

#include "core/config_params.h"

namespace seamline::testing {

ParamValue perturbedValue(const ParamInfo& p, const ParamValue& v);

// Values to move a key to when the small step of perturbedValue changes nothing on
// a cloud, in the order to try them: that step first, then larger ones (x3, /3,
// x10, /10 and the limits of a number, counts up to 50000; a box or a range that cuts the part; a
// viewpoint behind it; the whole range and either half of an integer range;
// every other choice). Only values the key accepts, none equal to `v`.
std::vector<ParamValue> perturbationCandidates(const ParamInfo& p, const ParamValue& v);

}  // namespace seamline::testing
