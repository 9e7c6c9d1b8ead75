// SPDX-License-Identifier: MIT
#include "plugins/params.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/suggest.h"

namespace armbench {
namespace {

// nlohmann writes NaN and Inf as null; say what they are.
std::string Dump(const nlohmann::json& v) {
  if (v.is_number_float() && !std::isfinite(v.get<double>()))
    return std::isnan(v.get<double>()) ? "NaN" : "Inf";
  return v.dump();
}

bool RuleHolds(ParamRule rule, double x) {
  if (!std::isfinite(x)) return false;
  switch (rule) {
    case ParamRule::kAny:
      return true;
    case ParamRule::kPositive:
      return x > 0;
    case ParamRule::kNonNegative:
      return x >= 0;
    case ParamRule::kOpenUnit:
      return x > 0 && x < 1;
    case ParamRule::kUnitInterval:
      return x > 0 && x <= 1;
    case ParamRule::kPositiveInt:
      return x >= 1 && x == std::floor(x) && x < 9.007199254740992e15;
    case ParamRule::kNonNegativeInt:
      return x >= 0 && x == std::floor(x) && x < 9.007199254740992e15;
  }
  return false;
}

std::string RuleText(ParamRule rule) {
  switch (rule) {
    case ParamRule::kAny:
      return "a finite number";
    case ParamRule::kPositive:
      return "a number > 0";
    case ParamRule::kNonNegative:
      return "a number >= 0";
    case ParamRule::kOpenUnit:
      return "a number in (0, 1)";
    case ParamRule::kUnitInterval:
      return "a number in (0, 1]";
    case ParamRule::kPositiveInt:
      return "an integer >= 1";
    case ParamRule::kNonNegativeInt:
      return "an integer >= 0";
  }
  return "a number";
}

std::string RuleText(ParamRule rule, double max) {
  if (!std::isfinite(max)) return RuleText(rule);
  char buf[32];
  // Integer bounds whole (2^64 printed as its digits, not 1.8446744073709552e+19).
  const bool integer = rule == ParamRule::kPositiveInt || rule == ParamRule::kNonNegativeInt;
  std::snprintf(buf, sizeof(buf), integer ? "%.0f" : "%.17g", max);
  if (rule == ParamRule::kPositiveInt) return std::string("an integer in [1, ") + buf + "]";
  if (rule == ParamRule::kNonNegativeInt) return std::string("an integer in [0, ") + buf + "]";
  return RuleText(rule) + " and <= " + buf;
}

double CheckNumber(const nlohmann::json& v, ParamRule rule, const std::string& file,
                   const std::string& path, double max = HUGE_VAL) {
  if (!v.is_number() || !RuleHolds(rule, v.get<double>()) || !(v.get<double>() <= max))
    throw InputError(file, path, "expected " + RuleText(rule, max) + ", got " + Dump(v));
  return v.get<double>();
}

}  // namespace

std::string DescribeRule(ParamKind kind, ParamRule rule) {
  switch (kind) {
    case ParamKind::kNumber:
      return RuleText(rule);
    case ParamKind::kVector:
      return "per-joint vector or one scalar, each " + RuleText(rule);
    case ParamKind::kBool:
      return "true or false";
    case ParamKind::kString:
      return "a string";
    case ParamKind::kJson:
      return "JSON, as described";
    case ParamKind::kTable:
      return "per-joint rows (n arrays of equal length), each entry " + RuleText(rule);
  }
  return "";
}

std::string DescribeSpec(const ParamSpec& spec) {
  if (spec.kind == ParamKind::kNumber) return RuleText(spec.rule, spec.max);
  return DescribeRule(spec.kind, spec.rule);
}

double ParamValues::Number(const std::string& name) const {
  auto it = numbers_.find(name);
  ARMBENCH_DEMAND(it != numbers_.end());
  return it->second;
}
const Eigen::VectorXd& ParamValues::Vector(const std::string& name) const {
  auto it = vectors_.find(name);
  ARMBENCH_DEMAND(it != vectors_.end());
  return it->second;
}
bool ParamValues::Bool(const std::string& name) const {
  auto it = bools_.find(name);
  ARMBENCH_DEMAND(it != bools_.end());
  return it->second;
}
const Eigen::MatrixXd& ParamValues::Table(const std::string& name) const {
  auto it = tables_.find(name);
  ARMBENCH_DEMAND(it != tables_.end());
  return it->second;
}
const std::string& ParamValues::String(const std::string& name) const {
  auto it = strings_.find(name);
  ARMBENCH_DEMAND(it != strings_.end());
  return it->second;
}

namespace {

// Every key of `object` is a parameter (or one of ignore_keys): a typo is bad input, never
// ignored.
void CheckKnownKeys(const std::vector<ParamSpec>& specs, const nlohmann::json& object,
                    const std::string& file, const std::string& prefix,
                    const std::vector<std::string>& ignore_keys) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string& key = it.key();
    if (std::find(ignore_keys.begin(), ignore_keys.end(), key) != ignore_keys.end()) continue;
    bool known =
        std::any_of(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == key; });
    if (!known) {
      std::vector<std::string> valid;
      for (const auto& s : specs) valid.push_back(s.name);
      valid.insert(valid.end(), ignore_keys.begin(), ignore_keys.end());
      throw InputError(file, prefix + key, "unknown field; " + ExpectedOneOf(key, valid));
    }
  }
}

// One value per joint, or one scalar for every joint.
Eigen::VectorXd ParseVector(const nlohmann::json& v, const ParamSpec& s, int n,
                            const std::string& file, const std::string& p) {
  Eigen::VectorXd vec(n);
  if (v.is_number()) {
    vec.setConstant(CheckNumber(v, s.rule, file, p));
  } else if (v.is_array()) {
    if (static_cast<int>(v.size()) != n)
      throw InputError(file, p,
                       "expected " + std::to_string(n) +
                           " values (one per joint) or one scalar, got " +
                           std::to_string(v.size()));
    for (int i = 0; i < n; ++i)
      vec[i] = CheckNumber(v[i], s.rule, file, p + "[" + std::to_string(i) + "]");
  } else {
    throw InputError(file, p, "expected " + DescribeRule(s.kind, s.rule) + ", got " + Dump(v));
  }
  return vec;
}

// One row per joint, every row as long as row 0.
Eigen::MatrixXd ParseTable(const nlohmann::json& v, const ParamSpec& s, int n,
                           const std::string& file, const std::string& p) {
  if (!v.is_array() || static_cast<int>(v.size()) != n)
    throw InputError(
        file, p, "expected " + std::to_string(n) + " rows (one array per joint), got " + Dump(v));
  size_t k = 0;
  for (int i = 0; i < n; ++i) {
    const std::string pi = p + "[" + std::to_string(i) + "]";
    if (!v[i].is_array())
      throw InputError(file, pi, "expected an array of numbers, got " + Dump(v[i]));
    if (i == 0) k = v[i].size();
    if (v[i].size() != k)
      throw InputError(file, pi,
                       "expected " + std::to_string(k) + " values (as row 0), got " +
                           std::to_string(v[i].size()));
  }
  Eigen::MatrixXd table(n, k);
  for (int i = 0; i < n; ++i)
    for (size_t c = 0; c < k; ++c)
      table(i, c) = CheckNumber(v[i][c], s.rule, file,
                                p + "[" + std::to_string(i) + "][" + std::to_string(c) + "]");
  return table;
}

// A string, one of the spec's choices when it lists them.
std::string ParseString(const nlohmann::json& v, const ParamSpec& s, const std::string& file,
                        const std::string& p) {
  if (!v.is_string()) throw InputError(file, p, "expected a string, got " + Dump(v));
  std::string str = v.get<std::string>();
  if (!s.choices.empty() && std::find(s.choices.begin(), s.choices.end(), str) == s.choices.end()) {
    std::string valid;
    for (const auto& c : s.choices) valid += (valid.empty() ? "" : ", ") + c;
    const std::string hint = DidYouMean(str, s.choices);
    throw InputError(
        file, p,
        "expected one of: " + valid + "; got " + Dump(v) + (hint.empty() ? "" : ";" + hint));
  }
  return str;
}

}  // namespace

ParamValues ParseParams(const std::vector<ParamSpec>& specs, const nlohmann::json& object, int n,
                        const std::string& file, const std::string& path,
                        const std::vector<std::string>& ignore_keys) {
  const std::string prefix = path.empty() ? "" : path + ".";
  if (!object.is_object()) throw InputError(file, path, "expected an object, got " + Dump(object));
  CheckKnownKeys(specs, object, file, prefix, ignore_keys);
  ParamValues out;
  for (const ParamSpec& s : specs) {
    const std::string p = prefix + s.name;
    nlohmann::json v = object.contains(s.name) ? object.at(s.name) : s.default_value;
    if (v.is_null() && s.optional) continue;
    if (v.is_null()) throw InputError(file, p, "required field is missing");
    switch (s.kind) {
      case ParamKind::kNumber:
        out.numbers_[s.name] = CheckNumber(v, s.rule, file, p, s.max);
        out.resolved_[s.name] = v;
        break;
      case ParamKind::kVector: {
        const Eigen::VectorXd vec = ParseVector(v, s, n, file, p);
        out.vectors_[s.name] = vec;
        out.resolved_[s.name] = std::vector<double>(vec.data(), vec.data() + n);
        break;
      }
      case ParamKind::kTable:
        out.tables_[s.name] = ParseTable(v, s, n, file, p);
        out.resolved_[s.name] = v;
        break;
      case ParamKind::kJson:
        out.resolved_[s.name] = v;
        break;
      case ParamKind::kBool:
        if (!v.is_boolean()) throw InputError(file, p, "expected true or false, got " + Dump(v));
        out.bools_[s.name] = v.get<bool>();
        out.resolved_[s.name] = v;
        break;
      case ParamKind::kString:
        out.strings_[s.name] = ParseString(v, s, file, p);
        out.resolved_[s.name] = v;
        break;
    }
  }
  return out;
}

}  // namespace armbench
