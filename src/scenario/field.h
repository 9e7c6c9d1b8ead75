// SPDX-License-Identifier: MIT
// One list per field (Drake's Serialize(Archive*) pattern). Each config struct declares its
// scenario fields once, in a member template
//
//   template <class Archive> void Serialize(Archive* a) {
//     a->Section("metrics", "scoring");
//     a->Visit("from", &metrics_from, Rule(kNonNegative), "start of the metrics window [s]");
//   }
//
// naming the field, the member it fills (whose initialiser is the default), its rule and its
// meaning. Member types: bool, numbers, std::string, Eigen::VectorXd (per joint), an enum
// (its name is choices[value]: OneOf lists the names in enum order), std::optional<T> (absent
// unless given; rule Derived()), and std::vector<double> / nlohmann::json (a structured value
// the owner checks after reading, e.g. a length that depends on another field; written back
// when non-empty / non-null). The archives in scenario/field_archives.h walk that list to build the
// schema (the validator's ParamSpec lists, `armbench list --schema`, docs/scenario.md), to copy
// validated values into the struct, and to write the resolved scenario.json.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "plugins/params.h"

namespace armbench {

constexpr double kPiRad = 3.141592653589793;  // pi, for angle defaults

// The rule of one field beyond its type (which comes from the member's C++ type).
struct FieldRule {
  ParamRule rule = ParamRule::kAny;
  double max = HUGE_VAL;             // inclusive upper bound of a number
  std::vector<std::string> choices;  // a string's allowed values (empty = any)
  bool required = false;             // no default: the field must be given
  bool derived = false;              // may be absent; the parser derives it (meaning says how)
  double fill = 0;                   // a per-joint vector's default, one value for every joint
  // Left out of the resolved scenario.json while it has its default value (a field added after
  // results were published: their scenario.json stays byte-identical).
  bool omit_default = false;
  // A per-joint vector whose entries are all equal is written back as that one scalar (a field
  // that was a scalar before it became per-joint: existing scenario.json files stay identical).
  bool scalar_when_uniform = false;
  // The kinds of a list entry this field belongs to (disturbances[].kind); empty = every kind.
  // A field of another kind is an error in the document and is not written back.
  std::vector<std::string> kinds;

  FieldRule Max(double m) const {
    FieldRule r = *this;
    r.max = m;
    return r;
  }
  FieldRule Required() const {
    FieldRule r = *this;
    r.required = true;
    return r;
  }
  FieldRule Derived() const {
    FieldRule r = *this;
    r.derived = true;
    return r;
  }
  FieldRule Fill(double x) const {
    FieldRule r = *this;
    r.fill = x;
    return r;
  }
  FieldRule OmitDefault() const {
    FieldRule r = *this;
    r.omit_default = true;
    return r;
  }
  FieldRule ScalarWhenUniform() const {
    FieldRule r = *this;
    r.scalar_when_uniform = true;
    return r;
  }
  FieldRule For(std::vector<std::string> k) const {
    FieldRule r = *this;
    r.kinds = std::move(k);
    return r;
  }
};

inline FieldRule Rule(ParamRule rule = ParamRule::kAny) {
  FieldRule r;
  r.rule = rule;
  return r;
}
inline FieldRule OneOf(std::vector<std::string> choices) {
  FieldRule r;
  r.choices = std::move(choices);
  return r;
}
inline FieldRule Required() { return Rule().Required(); }

// A field that is documented and validated by its owner's own code, with no struct member
// (variants[].set, sweep.axes[].values ...): the archives other than the schema skip it.
struct DocOnly {
  ParamKind kind;
};

}  // namespace armbench
