// SPDX-License-Identifier: MIT
#include "scenario/study_catalog.h"

#include "core/error.h"
#include "scenario/scenario.h"

namespace armbench {

std::vector<std::string> StudyCatalog::Names() const {
  std::vector<std::string> names;
  for (const Entry& e : studies) names.push_back(e.name);
  return names;
}

std::string StudyCatalog::NamesText(const std::string& separator) const {
  std::string text;
  for (const Entry& e : studies) text += (text.empty() ? "" : separator) + e.name;
  return text;
}

void StudyCatalog::CheckAccepts(const Scenario& s, const std::string& file) const {
  for (const Entry& e : studies)
    if (e.name == s.report) {
      if (e.accepts) e.accepts(s, file);
      return;
    }
  ARMBENCH_DEMAND(false && "the schema checked the `report` choice");
}

std::string StudyCatalog::ChildReport(const std::string& report) const {
  for (const Entry& e : studies)
    if (e.name == report && !e.child_report.empty()) return e.child_report;
  return "none";
}

std::vector<MemberDraw> StudyCatalog::MemberDraws(const Scenario& s) const {
  for (const StudySection& section : sections)
    if (section.member_draws)
      if (std::vector<MemberDraw> draws = section.member_draws(s); !draws.empty()) return draws;
  return {};
}

const StudySection* StudyCatalog::FindSection(const std::string& path) const {
  for (const StudySection& section : sections)
    if (section.path == path) return &section;
  return nullptr;
}

}  // namespace armbench
