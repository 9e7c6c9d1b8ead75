// SPDX-License-Identifier: MIT
// The study table (src/studies/registry.cc): it is the one list of studies the schema, the
// loader and the committed scenarios and golden files agree with; each study's load-time rule
// rejects a scenario it cannot read with one line; a study's analysis runs because the study
// asks, not because of the observers a run has; controllers state their own torque bound.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include "build_info.h"
#include "controllers/registry.h"
#include "core/error.h"
#include "runner/batch.h"
#include "runner/runner.h"
#include "scenario/schema.h"
#include "scenario/study_catalog.h"
#include "scenario/study_section.h"
#include "studies/run_study.h"
#include "studies/study.h"

namespace armbench::test_studies {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

const std::string kRoot = ARMBENCH_SOURCE_DIR;

// The study table's names, in order, are the catalog's and the schema's `report` choices;
// FindStudy finds "none" and no unknown name.
TEST(Studies, TableGivesReportChoices) {
  std::vector<std::string> names;
  for (const StudyInfo& s : StudyRegistry()) names.push_back(s.name);
  EXPECT_EQ(names, RegisteredStudyCatalog()->Names());
  bool found = false;
  const std::vector<SchemaSection> schema = ScenarioSchema(RegisteredStudyCatalog());
  for (const ParamSpec& p : schema.front().fields) {
    if (p.name == "report") {
      EXPECT_EQ(p.choices, names);
      found = true;
    }
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(FindStudy("none")->name, std::string("none"));
  EXPECT_EQ(FindStudy("pid"), nullptr);
}

// The loader knows studies only through the catalog it is handed (scenario/study_catalog.h):
// a catalog of its own gives `report` its choices and its own load-time shape check.
TEST(Studies, LoaderUsesTheCatalogItIsHanded) {
  auto catalog = std::make_shared<StudyCatalog>();
  catalog->studies = {{"none", nullptr, ""},
                      {"demo",
                       [](const Scenario&, const std::string& file) {
                         throw InputError(file, "report", "demo rejects every scenario");
                       },
                       ""}};
  const std::string file = kRoot + "/scenarios/arm3_sim2.json";
  auto error = [&](const std::vector<std::string>& sets) -> std::string {
    try {
      LoadScenario(file, sets, catalog);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error({"report=demo"}), file + ": report: demo rejects every scenario");
  // The committed file asks for controller_study, which this catalog does not hold.
  EXPECT_NE(error({}).find(file + ": report: "), std::string::npos) << error({});
  EXPECT_NE(error({}).find("none, demo"), std::string::npos) << error({});
  EXPECT_EQ(LoadScenario(file, {"report=none"}, catalog).studies, catalog);
}

// Every scenarios/*.json is listed by exactly one study, the one its `report` names, and every
// listed file exists.
TEST(Studies, ScenariosListedByStudy) {
  std::set<std::string> listed;
  for (const StudyInfo& study : StudyRegistry())
    for (const std::string& f : study.scenarios) {
      EXPECT_TRUE(fs::exists(kRoot + "/" + f)) << study.name << " lists " << f;
      EXPECT_TRUE(listed.insert(f).second) << f << " listed twice";
      EXPECT_EQ(LoadScenario(kRoot + "/" + f, {}, RegisteredStudyCatalog()).report, study.name)
          << f;
    }
  for (const auto& e : fs::directory_iterator(kRoot + "/scenarios")) {
    if (e.path().extension() == ".json") {
      EXPECT_TRUE(listed.count("scenarios/" + e.path().filename().string()))
          << e.path() << " belongs to no study";
    }
  }
}

// Every golden file in results/golden/MANIFEST is listed by the study its scenario reports to.
TEST(Studies, GoldenListedByStudy) {
  std::ifstream manifest(kRoot + "/results/golden/MANIFEST");
  std::string line;
  int lines = 0;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string golden, scenario;
    words >> golden >> scenario;
    const StudyInfo* study =
        FindStudy(LoadScenario(kRoot + "/" + scenario, {}, RegisteredStudyCatalog()).report);
    ASSERT_NE(study, nullptr) << line;
    EXPECT_NE(std::find(study->golden.begin(), study->golden.end(), golden), study->golden.end())
        << study->name << " does not list " << golden;
    ++lines;
  }
  EXPECT_GT(lines, 0);
}

// The study's rule, at load, one line: a report given the wrong kind of scenario, or a variant
// the study cannot read.
TEST(Studies, RejectsUnreadableScenario) {
  struct Case {
    const char* scenario;
    const char* set;
    const char* message;
  };
  for (const Case& c :
       {Case{"arm3_sim2.json", "report=sweep",
             "report: sweep needs a sweep (sweep.axes); this scenario has variants"},
        Case{"er3_table2.json", "report=controller_study",
             "report: controller_study needs variants (one controller each, setpoint "
             "reference); this scenario has a single run"},
        Case{"arm3_sim2.json", "variants[1].set.reference.kind=sinusoid",
             "variants sopd: report: controller_study needs a setpoint reference in every "
             "variant"}}) {
    try {
      LoadScenario(kRoot + "/scenarios/" + c.scenario, {c.set}, RegisteredStudyCatalog());
      ADD_FAILURE() << c.scenario << " --set " << c.set << " was accepted";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(c.message), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
}

// A run's observer analysis (Table 2) and the controller study's synchronization error come
// from the study the scenario names, not from the run's observer kinds or reference.
TEST(Studies, AnalysisRunsBecauseTheStudyAsks) {
  const std::vector<std::string> short_run = {"duration=0.3", "metrics.from=0.1"};
  auto run = [&](const std::string& file, std::vector<std::string> sets) {
    for (const auto& s : short_run) sets.push_back(s);
    const Scenario s = LoadScenario(kRoot + "/scenarios/" + file, sets, RegisteredStudyCatalog());
    ResultTree out;
    BatchOptions o;
    o.quiet = true;
    return RunStudy(s, o, out).metrics;
  };
  EXPECT_TRUE(run("er3_table2.json", {}).contains("table2"));
  EXPECT_FALSE(run("er3_table2.json", {"report=none"}).contains("table2"));
  const json study = run("arm3_all.json", {});
  const json none = run("arm3_all.json", {"report=none"});
  for (const char* label : {"sofpd_s", "lopd_s"}) {
    EXPECT_TRUE(study["runs"][label]["setpoint"].contains("sync_error_max")) << label;
    EXPECT_TRUE(none["runs"][label].contains("setpoint")) << label;
    EXPECT_FALSE(none["runs"][label]["setpoint"].contains("sync_error_max")) << label;
  }
  EXPECT_TRUE(study["report"]["runs"]["sofpd_s"].contains("bound_eq22"));
  EXPECT_FALSE(study["report"]["runs"]["lopd_s"].contains("bound_eq22"));
}

// The bound of eq. (22) comes from the controller: the saturated laws state it, LOPD+S (linear)
// and PD+ do not; no study lists controller names for it.
TEST(Studies, ControllersStateTorqueBound) {
  const Scenario all =
      LoadScenario(kRoot + "/scenarios/arm3_all.json", {}, RegisteredStudyCatalog());
  const Eigen::Vector3d kappa(0.0, 3.085, 0.99);
  int bounded = 0;
  for (const ChildSpec& c : ExpandChildren(all)) {
    PreparedRun run = PrepareRun(ChildScenario(all, c));
    const auto bound = run.controller->TorqueBound(kappa);
    const bool linear = run.scenario.controller.kind == "lopd_s";
    EXPECT_EQ(bound.has_value(), !linear) << run.scenario.controller.kind;
    if (bound) {
      ++bounded;
      ASSERT_EQ(bound->size(), 3);
      for (int j = 0; j < 3; ++j) EXPECT_GT((*bound)[j], kappa[j]);
    }
  }
  EXPECT_EQ(bounded, 4);
  Scenario pd = LoadScenario(kRoot + "/scenarios/er3_table2.json", {}, RegisteredStudyCatalog());
  EXPECT_FALSE(PrepareRun(pd).controller->TorqueBound(Eigen::VectorXd::Zero(6)).has_value());
}

// A section a study declares (here a toy one, declared by this test alone).
struct ToySection {
  static constexpr const char* kPath = "toy";
  double gain = 1;
  template <class Archive>
  void Serialize(Archive* a) {
    a->Section(kPath, "a toy study's section");
    a->Visit("gain", &gain, Rule(ParamRule::kPositive), "toy gain");
  }
  void Check(const SectionContext& c) const {
    if (gain > 10) throw InputError(c.file, "toy.gain", "expected at most 10");
  }
  bool WrittenFor(const Scenario&) const { return true; }
};

// The scenario layer validates, stores, documents and writes back a study's section from its
// declaration in the catalog alone: the typed value is read with SectionOf, a bad value is one
// line naming the field, and a catalog without the section rejects the key as unknown.
TEST(Studies, SectionsComeFromTheCatalog) {
  auto with_toy = std::make_shared<StudyCatalog>(*RegisteredStudyCatalog());
  with_toy->sections.push_back(DeclareStudySection<ToySection>());
  const std::shared_ptr<const StudyCatalog> catalog = with_toy;
  const std::string file = kRoot + "/scenarios/er3_table2.json";
  const Scenario s = LoadScenario(file, {"toy.gain=3"}, catalog);
  EXPECT_EQ(SectionOf<ToySection>(s).gain, 3);
  EXPECT_EQ(ResolvedScenarioJson(s)["toy"]["gain"], 3);
  bool documented = false;
  for (const SchemaSection& section : ScenarioSchema(catalog))
    documented = documented || (section.path == "toy" && section.fields.at(0).name == "gain");
  EXPECT_TRUE(documented);
  EXPECT_EQ(SectionOf<ToySection>(LoadScenario(file, {}, catalog)).gain, 1);  // its default
  for (const auto& [set, catalog_used, expected] :
       {std::tuple{"toy.gain=11", catalog, "toy.gain: expected at most 10"},
        std::tuple{"toy.gain=-1", catalog, "toy.gain"},
        std::tuple{"toy.gain=3", RegisteredStudyCatalog(), "toy: unknown field"}}) {
    try {
      LoadScenario(file, {set}, catalog_used);
      ADD_FAILURE() << set << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace armbench::test_studies
