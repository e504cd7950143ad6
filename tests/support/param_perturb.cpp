#include "support/param_perturb.h"

#include <algorithm>
#include <cmath>

namespace seamline::testing {

namespace {

double movedReal(const ParamInfo& p, double x) {
  if (std::isinf(x)) return x > 0 ? 10.0 : -10.0;
  if (x == 0) return std::isinf(p.max) ? std::max(p.min, 0.0) + 0.5 : std::max(p.min, 0.0) + 0.1 * (p.max - std::max(p.min, 0.0));
  const double up = x * 1.25;
  return up <= p.max ? up : x * 0.8;
}

}  // namespace

ParamValue perturbedValue(const ParamInfo& p, const ParamValue& v) {
  switch (p.kind) {
    case ParamKind::Bool: return !std::get<bool>(v);
    case ParamKind::Int: {
      const long long i = std::get<long long>(v);
      if (i == 0 && p.zero_means_off) return static_cast<long long>(std::max(p.min, 1.0));  // off to the smallest on
      return i + 1 <= p.max ? i + 1 : i - 1;
    }
    case ParamKind::Real: return movedReal(p, std::get<double>(v));
    case ParamKind::Range: {
      const Range r = std::get<Range>(v);
      return Range{movedReal(p, r.min), movedReal(p, r.max)};
    }
    case ParamKind::IntRange: {
      IntRange r = std::get<IntRange>(v);
      if (r.min + 1 <= r.max || p.wraps) r.min = r.min + 1 <= p.max ? r.min + 1 : r.min - 1;
      else r.max = std::min<int>(static_cast<int>(p.max), r.max + 1);
      return r;
    }
    case ParamKind::Vector3: return Eigen::Vector3d(std::get<Eigen::Vector3d>(v) + Eigen::Vector3d(0.01, -0.02, 0.03));
    case ParamKind::Choice: {
      const std::string& s = std::get<std::string>(v);
      const auto it = std::find(p.choices.begin(), p.choices.end(), s);
      const auto next = (it == p.choices.end() || it + 1 == p.choices.end()) ? p.choices.begin() : it + 1;
      return *next;
    }
  }
  return v;
}

}  // namespace seamline::testing
