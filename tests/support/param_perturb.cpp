#include "support/param_perturb.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace seamline::testing {

namespace {

double movedReal(const ParamInfo& p, double x) {
  if (std::isinf(x)) return x > 0 ? 10.0 : -10.0;
  if (x == 0)
    return std::isinf(p.max) ? std::max(p.min, 0.0) + 0.5 : std::max(p.min, 0.0) + 0.1 * (p.max - std::max(p.min, 0.0));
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
      if (r.min + 1 <= r.max || p.wraps)
        r.min = r.min + 1 <= p.max ? r.min + 1 : r.min - 1;
      else
        r.max = std::min<int>(static_cast<int>(p.max), r.max + 1);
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

std::vector<ParamValue> perturbationCandidates(const ParamInfo& p, const ParamValue& v) {
  std::vector<ParamValue> out{perturbedValue(p, v)};
  if (p.kind == ParamKind::Real) {
    const double x = std::get<double>(v);
    if (std::isinf(x))
      out.insert(out.end(), {0.8, 0.7});
    else if (x != 0)
      for (double f : {3.0, 1 / 3.0, 10.0, 0.1}) out.push_back(x * f);
    if (std::isfinite(p.max)) out.push_back(p.max);
    if (std::isfinite(p.min))
      out.push_back(p.min_exclusive ? p.min + 1e-3 * (std::min(p.max, p.min + 1) - p.min) : p.min);
  } else if (p.kind == ParamKind::Int) {
    const long long i = std::get<long long>(v);
    for (long long j : {i * 3, i / 3, i * 10, i / 10, 1LL, 2LL, 50LL, 500LL, 5000LL, 50000LL}) out.push_back(j);
  } else if (p.kind == ParamKind::Range) {
    out.insert(out.end(), {Range{0.0, 0.8}, Range{-0.1, 0.1}});
  } else if (p.kind == ParamKind::Bool) {
    out.push_back(!std::get<bool>(v));
  } else if (p.kind == ParamKind::Vector3) {
    out.push_back(Eigen::Vector3d(0, 0, 3));
  } else if (p.kind == ParamKind::IntRange) {
    const IntRange r = std::get<IntRange>(v);
    const int top = static_cast<int>(p.max), mid = (r.min + r.max) / 2;
    out.insert(out.end(), {IntRange{0, top}, IntRange{r.min, mid}, IntRange{mid, r.max}, IntRange{r.min + 1, r.max}});
  } else if (p.kind == ParamKind::Choice) {
    for (const auto& c : p.choices) out.push_back(c);
  }
  std::vector<ParamValue> valid;
  for (const auto& c : out) {
    if (c == v) continue;
    try {
      p.check(c);
      valid.push_back(c);
    } catch (const Error&) {
    }
  }
  return valid;
}

}  // namespace seamline::testing
