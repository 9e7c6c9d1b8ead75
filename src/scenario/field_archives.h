// SPDX-License-Identifier: MIT
// The archives that walk a config struct's field list (scenario/field.h):
//   SchemaArchive  the ParamSpec list of every section (defaults from a default-constructed
//                  struct), for the validator, `armbench list --schema` and docs/scenario.md;
//   ReadArchive    copies one section's validated values (ParamValues) into the struct;
//   WriteArchive   writes every field into the resolved scenario.json;
//   FieldNamesArchive  the fields of one kind of a list entry (disturbances[]).
// Parsing a section is ParseParams(schema section) followed by ReadArchive, so every field's
// messages are the validator's one-line InputErrors.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/error.h"
#include "scenario/field.h"
#include "scenario/schema.h"

namespace armbench {
namespace field_detail {

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

// A structured value its owner checks after reading (no ParamValues accessor of its own).
template <class T>
constexpr bool kOwnerChecked =
    std::is_same_v<T, std::vector<double>> || std::is_same_v<T, nlohmann::json>;

template <class T>
ParamKind KindOf() {
  if constexpr (IsOptional<T>::value) {
    return KindOf<typename T::value_type>();
  } else {
    if constexpr (std::is_enum_v<T>) return ParamKind::kString;
    if constexpr (std::is_same_v<T, bool>) return ParamKind::kBool;
    if constexpr (std::is_same_v<T, std::string>) return ParamKind::kString;
    if constexpr (std::is_same_v<T, Eigen::VectorXd>) return ParamKind::kVector;
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) return ParamKind::kNumber;
    return ParamKind::kJson;
  }
}

// One validated value of ParamValues as a member of type T (not an owner-checked type).
template <class T>
T ValueOf(const ParamValues& v, const char* name, const FieldRule& r) {
  if constexpr (std::is_same_v<T, bool>) {
    return v.Bool(name);
  } else if constexpr (std::is_same_v<T, std::string>) {
    return v.String(name);
  } else if constexpr (std::is_same_v<T, Eigen::VectorXd>) {
    return v.Vector(name);
  } else if constexpr (std::is_enum_v<T>) {
    const std::string& s = v.String(name);
    size_t i = 0;
    while (i < r.choices.size() && r.choices[i] != s) ++i;
    ARMBENCH_DEMAND(i < r.choices.size() && "an enum field lists its names in OneOf");
    return static_cast<T>(i);
  } else {
    return static_cast<T>(v.Number(name));
  }
}

// A member's value as scenario.json records it.
template <class T>
nlohmann::json JsonOf(const T& member, const FieldRule& r) {
  if constexpr (std::is_same_v<T, Eigen::VectorXd>) {
    if (r.scalar_when_uniform && member.size() > 0 && (member.array() == member[0]).all())
      return member[0];
    return std::vector<double>(member.data(), member.data() + member.size());
  } else if constexpr (std::is_enum_v<T>)
    return r.choices.at(static_cast<size_t>(member));
  else
    return member;
}

inline std::vector<std::string> Split(const std::string& path) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (start <= path.size() && !path.empty()) {
    const size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

}  // namespace field_detail

class SchemaArchive {
 public:
  // kStandalone: one struct's own sections (a study section, SectionSchema<T>): a parent
  // declared elsewhere in the document is not looked up.
  enum Mode { kDocument, kStandalone };
  explicit SchemaArchive(Mode mode = kDocument) : mode_(mode) {}

  // Starts a section. Its parents (default: the path without its last component) list it
  // among their subsections, e.g. "plant.friction" is subsection "friction" of "plant".
  void Section(const std::string& path, const std::string& meaning,
               const std::vector<std::string>& parents = {{"\x01"}}) {
    current_ = Find(path);
    if (!current_) {
      sections_.push_back({path, meaning, {}, {}});
      current_ = &sections_.back();
    }
    current_index_ = static_cast<size_t>(current_ - sections_.data());
    std::vector<std::string> owners = parents;
    std::string leaf = path;
    if (owners.size() == 1 && owners[0] == "\x01") {
      const size_t dot = path.rfind('.');
      owners = {dot == std::string::npos ? "" : path.substr(0, dot)};
    }
    const size_t dot = path.rfind('.');
    if (dot != std::string::npos) leaf = path.substr(dot + 1);
    if (leaf.size() > 2 && leaf.compare(leaf.size() - 2, 2, "[]") == 0)
      leaf.resize(leaf.size() - 2);
    if (path.empty()) return;
    for (const std::string& owner : owners) {
      SchemaSection* o = Find(owner);
      if (!o && mode_ == kStandalone) continue;
      ARMBENCH_DEMAND(o && "a section's parent is declared before it");
      o->subsections.push_back(leaf);
    }
    current_ = &sections_[current_index_];
  }

  template <class T>
  void Visit(const char* name, T* member, const FieldRule& r, const char* meaning) {
    ParamSpec spec = Spec(name, field_detail::KindOf<T>(), r, meaning);
    // An integer member holds no more than its type can: a larger value is bad input, never
    // an out-of-range conversion (draws = 2147483648 into an int).
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>)
      spec.max = std::min(spec.max, static_cast<double>(std::numeric_limits<T>::max()));
    if constexpr (field_detail::IsOptional<T>::value || field_detail::kOwnerChecked<T>) {
      spec.optional = true;  // absent unless given (an owner-checked value: the owner says)
    } else if (!r.required && !r.derived) {
      if constexpr (std::is_same_v<T, Eigen::VectorXd>)
        spec.default_value = r.fill;
      else
        spec.default_value = field_detail::JsonOf(*member, r);
    }
    Add(std::move(spec));
  }
  void Visit(const char* name, DocOnly doc, const FieldRule& r, const char* meaning) {
    ParamSpec spec = Spec(name, doc.kind, r, meaning);
    if (!r.required && !r.derived) spec.default_value = "";
    Add(std::move(spec));
  }
  // An optional sub-struct in a section of its own (a nominal model's own friction): `visit`
  // declares its fields. Documented with the sub-struct's defaults.
  template <class T, class F>
  void VisitOptional(const std::string& path, const std::string& meaning, std::optional<T>*,
                     F&& visit) {
    Section(path, meaning);
    T scratch{};
    visit(&scratch);
  }
  // Another struct's list, declared where it appears in the document.
  template <class T>
  void Include() {
    T scratch{};
    scratch.Serialize(this);
  }
  // The study sections of the catalog `s` was loaded against (scenario/study_section.h).
  template <class S>
  void StudySections(S* s) {
    if (!s->studies) return;
    for (const auto& section : s->studies->sections) section.declare(this);
  }

  std::vector<SchemaSection> Take() { return std::move(sections_); }

 private:
  SchemaSection* Find(const std::string& path) {
    for (auto& s : sections_)
      if (s.path == path) return &s;
    return nullptr;
  }
  static ParamSpec Spec(const char* name, ParamKind kind, const FieldRule& r, const char* meaning) {
    ParamSpec spec;
    spec.name = name;
    spec.kind = kind;
    spec.rule = r.rule;
    spec.meaning = meaning;
    spec.choices = r.choices;
    spec.optional = r.derived;
    spec.max = r.max;
    return spec;
  }
  void Add(ParamSpec spec) { sections_[current_index_].fields.push_back(std::move(spec)); }

  Mode mode_;
  std::vector<SchemaSection> sections_;
  SchemaSection* current_ = nullptr;
  size_t current_index_ = 0;
};

// Copies the validated values of section `path` into the struct's members.
class ReadArchive {
 public:
  ReadArchive(const std::string& path, const ParamValues& values) : path_(path), v_(values) {}

  void Section(const std::string& path, const std::string&, const std::vector<std::string>& = {}) {
    active_ = path == path_;
  }
  template <class T>
  void Visit(const char* name, T* member, const FieldRule& r, const char*) {
    if (!active_ || !v_.Has(name)) return;
    if constexpr (field_detail::IsOptional<T>::value)
      *member = field_detail::ValueOf<typename T::value_type>(v_, name, r);
    else if constexpr (std::is_same_v<T, nlohmann::json>)
      *member = v_.Resolved().at(name);
    else if constexpr (!field_detail::kOwnerChecked<T>)
      *member = field_detail::ValueOf<T>(v_, name, r);
    // std::vector<double>: read and checked by the owner (its length depends on other fields)
  }
  void Visit(const char*, DocOnly, const FieldRule&, const char*) {}
  template <class T, class F>
  void VisitOptional(const std::string& path, const std::string& meaning, std::optional<T>* member,
                     F&& visit) {
    if (path != path_) return;  // only reading its own section creates the sub-struct
    Section(path, meaning);
    if (!member->has_value()) member->emplace();
    visit(&**member);
  }
  template <class T>
  void Include() {}
  template <class S>
  void StudySections(S*) {}  // each parsed by its own StudySection::parse

 private:
  std::string path_;
  const ParamValues& v_;
  bool active_ = false;
};

// Writes every member into `root` at its section's path relative to `base` ("" for the
// Scenario, "nominal" for a NominalConfig written into its plugin's "nominal" object).
class WriteArchive {
 public:
  // `kind`: an entry of a list of kinds (disturbances[]) writes only the fields of its kind.
  // `schema`: where an OmitDefault field's default is looked up; null: the scenario's.
  explicit WriteArchive(nlohmann::json* root, std::string base = "", std::string kind = "",
                        const std::vector<SchemaSection>* schema = nullptr)
      : root_(root), base_(std::move(base)), kind_(std::move(kind)), schema_(schema) {}

  void Section(const std::string& path, const std::string&, const std::vector<std::string>& = {}) {
    active_ = false;
    // arrays: written entry by entry by their owner (base = the array's section)
    if (path.find("[]") != std::string::npos &&
        (base_.empty() || path.compare(0, base_.size(), base_) != 0))
      return;
    std::string rel = path;
    if (!base_.empty()) {
      if (rel.compare(0, base_.size(), base_) != 0) return;
      rel = rel.substr(base_.size());
      if (!rel.empty() && rel[0] == '.') rel = rel.substr(1);
    }
    keys_ = field_detail::Split(rel);
    section_ = path;
    active_ = true;
  }
  template <class T>
  void Visit(const char* name, T* member, const FieldRule& r, const char*) {
    if (!active_) return;
    if (!kind_.empty() && !r.kinds.empty() &&
        std::find(r.kinds.begin(), r.kinds.end(), kind_) == r.kinds.end())
      return;              // a field of another kind
    nlohmann::json value;  // null = not written (absent optional, empty owner-checked value)
    if constexpr (field_detail::IsOptional<T>::value) {
      if (member->has_value()) value = field_detail::JsonOf(**member, r);
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      if (!member->empty()) value = *member;
    } else if constexpr (std::is_same_v<T, Eigen::VectorXd>) {
      if (!r.derived || member->size() > 0) value = field_detail::JsonOf(*member, r);
    } else {
      value = field_detail::JsonOf(*member, r);
    }
    if (value.is_null()) return;
    if (r.omit_default && !std::is_same_v<T, Eigen::VectorXd>) {
      for (const ParamSpec& spec : SectionFields())
        if (spec.name == name && value == spec.default_value) return;
    }
    nlohmann::json* target = root_;  // created on the first field: no empty sections
    for (const std::string& key : keys_) target = &(*target)[key];
    (*target)[name] = std::move(value);
  }
  void Visit(const char*, DocOnly, const FieldRule&, const char*) {}
  template <class T, class F>
  void VisitOptional(const std::string& path, const std::string& meaning, std::optional<T>* member,
                     F&& visit) {
    if (!member->has_value()) return;
    Section(path, meaning);
    visit(&**member);
  }
  template <class T>
  void Include() {}
  // The study sections write themselves (StudySection::write), at the top level only.
  template <class S>
  void StudySections(S* s) {
    if (!base_.empty() || !s->studies) return;
    for (const auto& section : s->studies->sections) section.write(*s, *root_);
  }

 private:
  const std::vector<ParamSpec>& SectionFields() const {
    if (!schema_) return SchemaFor(section_).fields;
    for (const SchemaSection& s : *schema_)
      if (s.path == section_) return s.fields;
    ARMBENCH_DEMAND(false && "a written section is in its schema");
    return schema_->front().fields;
  }

  nlohmann::json* root_;
  std::string base_;
  std::string kind_;
  const std::vector<SchemaSection>* schema_;
  std::vector<std::string> keys_;
  std::string section_;
  bool active_ = false;
};

// The names of the fields an entry of kind `kind` may have (FieldRule::kinds).
class FieldNamesArchive {
 public:
  explicit FieldNamesArchive(std::string kind) : kind_(std::move(kind)) {}
  void Section(const std::string&, const std::string&, const std::vector<std::string>& = {}) {}
  template <class T>
  void Visit(const char* name, T*, const FieldRule& r, const char*) {
    if (r.kinds.empty() || std::find(r.kinds.begin(), r.kinds.end(), kind_) != r.kinds.end())
      names_.push_back(name);
  }
  void Visit(const char* name, DocOnly, const FieldRule& r, const char* m) {
    Visit(name, static_cast<int*>(nullptr), r, m);
  }
  template <class T>
  void Include() {}
  template <class S>
  void StudySections(S*) {}
  std::vector<std::string> Take() { return std::move(names_); }

 private:
  std::string kind_;
  std::vector<std::string> names_;
};

// Helpers over a struct with a Serialize(Archive*) member.
template <class T>
void ReadSection(T* object, const std::string& path, const ParamValues& values) {
  ReadArchive a(path, values);
  object->Serialize(&a);
}
template <class T>
void WriteFields(T* object, nlohmann::json* root, const std::string& base = "",
                 const std::string& kind = "", const std::vector<SchemaSection>* schema = nullptr) {
  WriteArchive a(root, base, kind, schema);
  object->Serialize(&a);
}
template <class T>
std::vector<std::string> FieldNamesOfKind(const std::string& kind) {
  FieldNamesArchive a(kind);
  T scratch{};
  scratch.Serialize(&a);
  return a.Take();
}

}  // namespace armbench
