// SPDX-License-Identifier: MIT
// A scenario section a study owns (the observer study's `pair`, the controller study's
// `ensemble.setpoints`, the collision study's `detection`, every study's `roundoff_check`): a
// config struct in the study's folder with its own field list (Serialize, scenario/field.h),
// declared to the scenario layer through the study table (StudyCatalog::sections). The scenario
// layer validates, documents and writes it back without naming it; the study reads its typed
// value with SectionOf<T>(scenario).
//
// A section struct T declares
//   static constexpr const char* kPath;                     its section path ("ensemble.setpoints")
//   template <class Archive> void Serialize(Archive* a);    a->Section(kPath, ...) and its fields
//   void Check(const SectionContext& c) const;              what no single field can say
//   bool WrittenFor(const Scenario& s) const;               false: left out of scenario.json
// and DeclareStudySection<T>() makes its table entry.
#pragma once

#include <Eigen/Core>
#include <any>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/field_archives.h"
#include "scenario/json_path.h"

namespace armbench {

struct Scenario;

// What a section's own check sees: the document (after --set), the file for messages, the
// section's object (empty when absent) and the scenario parsed so far (every core section).
struct SectionContext {
  const nlohmann::json& doc;
  const std::string& file;
  const nlohmann::json& section;  // the section's object; {} when the document has none
  bool given;                     // the document has the section
  const Scenario& scenario;
};

// One ensemble member's start and setpoint drawn by a study's section (the controller study's
// setpoint draws): the member runs from q(0) = q0 at rest towards the setpoint reference.q = q_d.
struct MemberDraw {
  Eigen::VectorXd q0, q_d;
};

struct StudySection {
  std::string path;
  // Its fields, into the schema (validation, `armbench list --schema`, docs/scenario.md).
  void (*declare)(SchemaArchive* a) = nullptr;
  // Validates the document's section (absent: every default), runs its Check and stores the
  // typed value in `s`. Throws InputError (one line naming the file and the field).
  void (*parse)(const nlohmann::json& doc, const std::string& file, Scenario& s) = nullptr;
  // Writes it into the resolved scenario.json `j` (nothing when not WrittenFor the scenario).
  void (*write)(const Scenario& s, nlohmann::json& j) = nullptr;
  // The ensemble members' draws beyond their seeds, in order; empty: none. Null: the section
  // draws nothing. The engine (runner/ensemble.h) asks every section through the catalog.
  std::vector<MemberDraw> (*member_draws)(const Scenario& s) = nullptr;
};

// The stored values of a scenario's study sections, by section path (std::any: the scenario
// layer does not know their types; each study reads its own through SectionOf<T>).
using StudySectionValues = std::map<std::string, std::any>;

namespace study_section_detail {
const StudySectionValues& ValuesOf(const Scenario& s);
StudySectionValues& MutableValuesOf(Scenario& s);
int JointsOf(const Scenario& s);
}  // namespace study_section_detail

// The schema of one struct's own sections, built once per type.
template <class T>
const std::vector<SchemaSection>& SectionSchema() {
  static const std::vector<SchemaSection> schema = [] {
    SchemaArchive a(SchemaArchive::kStandalone);
    T scratch{};
    scratch.Serialize(&a);
    return a.Take();
  }();
  return schema;
}

// The scenario's value of study section T; its defaults when the scenario has none (a scenario
// built in code, or parsed against a catalog without the study).
template <class T>
const T& SectionOf(const Scenario& s) {
  const StudySectionValues& values = study_section_detail::ValuesOf(s);
  const auto it = values.find(T::kPath);
  if (it == values.end()) {
    static const T defaults{};
    return defaults;
  }
  return std::any_cast<const T&>(it->second);
}

// The same, to change (a derived run's scenario, a test's); created with its defaults.
template <class T>
T& MutableSectionOf(Scenario& s) {
  std::any& value = study_section_detail::MutableValuesOf(s)[T::kPath];
  if (!value.has_value()) value = T{};
  return std::any_cast<T&>(value);
}

template <class T>
StudySection DeclareStudySection(std::vector<MemberDraw> (*member_draws)(const Scenario&) = nullptr) {
  StudySection section;
  section.path = T::kPath;
  section.declare = [](SchemaArchive* a) {
    T scratch{};
    scratch.Serialize(a);
  };
  section.parse = [](const nlohmann::json& doc, const std::string& file, Scenario& s) {
    const nlohmann::json found = ObjectAt(doc, T::kPath, file);
    const nlohmann::json object = found.is_null() ? nlohmann::json::object() : found;
    T value;
    ReadSection(&value, T::kPath,
                ParseParams(SectionSchema<T>().front().fields, object,
                            study_section_detail::JointsOf(s), file, T::kPath));
    value.Check(SectionContext{doc, file, object, !found.is_null(), s});
    MutableSectionOf<T>(s) = std::move(value);
  };
  section.write = [](const Scenario& s, nlohmann::json& j) {
    T value = SectionOf<T>(s);  // the archives visit members through non-const pointers
    if (value.WrittenFor(s)) WriteFields(&value, &j, "", "", &SectionSchema<T>());
  };
  section.member_draws = member_draws;
  return section;
}

}  // namespace armbench
