// SPDX-License-Identifier: MIT
// Declared parameters of a plugin (controller, observer, reference). Each plugin lists its
// parameters once; the same list drives validation of the scenario, the defaults written to
// the resolved scenario.json, and `armbench list`. Validation happens once at load time.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace armbench {

enum class ParamKind {
  kNumber,  // one real number
  kVector,  // per-joint vector: a JSON array of length n, or a scalar broadcast to all joints
  kBool,
  kString,
  kTable,  // per-joint rows: a JSON array of n arrays of numbers, all rows the same length K
  kJson,   // structured value checked by its owner (variants, sweep axes); documentation only
};

enum class ParamRule {
  kAny,             // any finite number
  kPositive,        // > 0
  kNonNegative,     // >= 0
  kOpenUnit,        // in (0, 1)
  kUnitInterval,    // in (0, 1]
  kPositiveInt,     // an integer >= 1
  kNonNegativeInt,  // an integer >= 0
};

struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::kNumber;
  nlohmann::json default_value;  // number, array, bool or string; null = required
  ParamRule rule = ParamRule::kAny;
  std::string meaning;                    // one line, shown by `armbench list`
  std::vector<std::string> choices = {};  // for kString: allowed values (empty = any)
  // When true and default_value is null, the parameter may be absent: ParamValues::Has() is
  // false and the plugin derives it (e.g. a2 = (a1 + 1) / 2). `meaning` says how.
  bool optional = false;
  // Upper bound (inclusive) of a number, checked before any conversion to an integer type.
  double max = HUGE_VAL;
};

// Validated parameter values. Built only by ParseParams, so every value present is valid.
class ParamValues {
 public:
  bool Has(const std::string& name) const { return resolved_.contains(name); }
  double Number(const std::string& name) const;
  const Eigen::VectorXd& Vector(const std::string& name) const;
  bool Bool(const std::string& name) const;
  const std::string& String(const std::string& name) const;
  // kTable: n x K matrix (row i = joint i).
  const Eigen::MatrixXd& Table(const std::string& name) const;
  // The fully resolved parameters (defaults filled in), for scenario.json.
  const nlohmann::json& Resolved() const { return resolved_; }

 private:
  friend ParamValues ParseParams(const std::vector<ParamSpec>&, const nlohmann::json&, int,
                                 const std::string&, const std::string&,
                                 const std::vector<std::string>&);
  std::map<std::string, double> numbers_;
  std::map<std::string, Eigen::VectorXd> vectors_;
  std::map<std::string, bool> bools_;
  std::map<std::string, std::string> strings_;
  std::map<std::string, Eigen::MatrixXd> tables_;
  nlohmann::json resolved_ = nlohmann::json::object();
};

// Validates `object` against `specs` for an arm with n joints. `file` and `path` prefix every
// error ("scenarios/x.json: controller.kp[2]: expected a number > 0, got -1"). Keys listed in
// `ignore_keys` (e.g. "kind", "id", "nominal") belong to the caller and are skipped. Unknown keys
// are errors. Throws InputError.
ParamValues ParseParams(const std::vector<ParamSpec>& specs, const nlohmann::json& object, int n,
                        const std::string& file, const std::string& path,
                        const std::vector<std::string>& ignore_keys = {});

// "a number > 0" etc., used in messages and in `armbench list`.
std::string DescribeRule(ParamKind kind, ParamRule rule);
// The same with the spec's upper bound: "an integer in [1, 100000000]".
std::string DescribeSpec(const ParamSpec& spec);

}  // namespace armbench
