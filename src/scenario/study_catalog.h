// SPDX-License-Identifier: MIT
// What the scenario layer knows about studies: a value handed in by whoever loads a scenario
// (the CLI, tests, fuzz and bench mains build it from the study table, src/studies/registry.cc,
// with RegisteredStudyCatalog()). The schema's `report` choices, the load-time check of a
// study's shape and the report a variant or sweep child records come from it, so scenario/ and
// runner/ neither name a study nor need the studies to link (dependency injection).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "plugin_host/catalog.h"
#include "scenario/study_section.h"

namespace armbench {

struct Scenario;

struct StudyCatalog {
  struct Entry {
    std::string name;  // a value of the scenario field `report`
    // Throws InputError (one line naming the file and `report`) when the study cannot read a
    // scenario of this shape; null: it reads any.
    void (*accepts)(const Scenario& s, const std::string& file) = nullptr;
    // The `report` each variant / sweep child records; "" = "none" (a child rerun alone makes
    // only the report a single run makes).
    std::string child_report;
  };
  std::vector<Entry> studies;  // in table order, "none" first
  // The sections studies own (scenario/study_section.h), in the order the schema lists them
  // (after the core sections); every scenario may hold each, whatever its `report`.
  std::vector<StudySection> sections;
  // The observer and controller kinds a scenario may name (built-ins plus the libraries given
  // with --plugin); null = the built-ins. A scenario's own `plugins` field adds to these.
  std::shared_ptr<const PluginCatalog> plugins;

  // The valid values of `report`, in table order.
  std::vector<std::string> Names() const;
  // The names joined by `separator`.
  std::string NamesText(const std::string& separator) const;
  // The study's own load-time rule; `report` is known to be one of Names().
  void CheckAccepts(const Scenario& s, const std::string& file) const;
  // The `report` a variant or sweep child of a scenario with this report records.
  std::string ChildReport(const std::string& report) const;
  // The ensemble members' draws of `s` (StudySection::member_draws): the first section's that
  // draws any; empty: the members differ by their seeds only.
  std::vector<MemberDraw> MemberDraws(const Scenario& s) const;
  // The study section at `path`; nullptr when no study owns one there.
  const StudySection* FindSection(const std::string& path) const;
};

}  // namespace armbench
