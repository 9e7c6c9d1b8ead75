// SPDX-License-Identifier: MIT
#include "fuzz_harness.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include "build_info.h"
#include "core/error.h"
#include "runner/batch.h"
#include "studies/run_study.h"
#include "studies/study.h"

namespace armbench::fuzz {
namespace fs = std::filesystem;

FuzzInput SplitFuzzInput(const std::string& text) {
  static const std::string kMarker = "\n--set ";
  FuzzInput in;
  size_t at = text.find(kMarker);
  in.document = text.substr(0, at);
  while (at != std::string::npos) {
    const size_t begin = at + kMarker.size();
    at = text.find(kMarker, begin);
    in.sets.push_back(text.substr(begin, at == std::string::npos ? at : at - begin));
  }
  return in;
}

Sandbox& Sandbox::Get() {
  static Sandbox sandbox;  // created on first use
  return sandbox;
}

Sandbox::Sandbox() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/armbench-fuzz-XXXXXX";
  if (!mkdtemp(pattern.data())) {
    std::perror("fuzz: mkdtemp");
    std::abort();
  }
  root_ = pattern;
  fs::create_directory(fs::path(root_) / "scenarios");
  fs::create_directory_symlink(fs::path(ARMBENCH_SOURCE_DIR) / "models",
                               fs::path(root_) / "models");
  // The committed scenarios beside the input, so a seed that names a `base` finds it.
  for (const auto& e : fs::directory_iterator(fs::path(ARMBENCH_SOURCE_DIR) / "scenarios"))
    if (e.path().extension() == ".json")
      fs::create_symlink(e.path(), fs::path(root_) / "scenarios" / e.path().filename());
}

Sandbox::~Sandbox() {
  std::error_code ec;
  fs::remove_all(root_, ec);  // removes the models symlink, never the models it points to
}

std::string Sandbox::WriteScenario(const std::string& document) const {
  const std::string path = root_ + "/scenarios/fuzz.json";
  std::ofstream(path, std::ios::binary | std::ios::trunc) << document;
  return path;
}

const char* OutcomeName(Outcome o) {
  switch (o) {
    case Outcome::kAccepted:
      return "accepted";
    case Outcome::kBadInput:
      return "bad input (InputError)";
    case Outcome::kRunFailed:
      return "run failed (RunFailed)";
    case Outcome::kSkipped:
      return "skipped by the harness";
  }
  return "?";
}

bool WithinHarnessBounds(const Scenario& s) {
  constexpr size_t kMaxRuns = 8, kMaxObservers = 8;
  if (s.observers.size() > kMaxObservers) return false;
  // An ensemble runs every child once per replicate (seeds x setpoint draws).
  const size_t draws = s.studies ? s.studies->MemberDraws(s).size() : 0;
  const size_t replicates =
      static_cast<size_t>(std::max(1, s.seeds)) * std::max<size_t>(1, draws);
  if (replicates > kMaxRuns) return false;
  if (s.variants.is_array() && s.variants.size() > kMaxRuns) return false;
  if (s.sweep.is_object() && s.sweep.contains("axes") && s.sweep["axes"].is_array()) {
    size_t runs = 1;
    for (const auto& axis : s.sweep["axes"]) {
      if (!axis.is_object() || !axis.contains("values") || !axis["values"].is_array()) continue;
      runs *= std::max<size_t>(1, axis["values"].size());
      if (runs > kMaxRuns) return false;
    }
  }
  return true;
}

namespace {

template <class Body>
Outcome Classify(Body&& body) {
  try {
    return body();
  } catch (const InputError&) {
    return Outcome::kBadInput;
  } catch (const RunFailed&) {
    return Outcome::kRunFailed;
  }
}

constexpr double kMaxDuration = 0.05;  // [s] simulated, per run
constexpr double kMaxSteps = 500;      // per run (a tiny timestep must not make it slow)

// Labels become output subdirectories. Escaping the output directory is a known finding
// (fixed in the validator); the run target must not write outside its
// sandbox meanwhile, so it leaves such inputs to the validate target.
bool IsPlainPathComponent(const std::string& label) {
  return !label.empty() && label != "." && label != ".." && label.find('/') == std::string::npos;
}

bool CheapAndContained(const Scenario& s, const std::vector<ChildSpec>& children) {
  for (const ChildSpec& c : children) {
    if (!c.label.empty() && !IsPlainPathComponent(c.label)) return false;
    const Scenario child = ChildScenario(s, c);
    if (!(child.duration <= kMaxDuration) || child.duration / child.timestep > kMaxSteps)
      return false;
  }
  return true;
}

}  // namespace

Outcome ValidateTarget(const std::string& bytes) {
  return Classify([&] {
    const FuzzInput in = SplitFuzzInput(bytes);
    const std::string file = Sandbox::Get().WriteScenario(in.document);
    Scenario s = LoadScenario(file, in.sets, RegisteredStudyCatalog());
    if (!WithinHarnessBounds(s)) return Outcome::kSkipped;
    for (const ChildSpec& c : ExpandChildren(s)) PrepareRun(ChildScenario(s, c));
    try {
      ParseScenario(ResolvedScenarioJson(s), file, RegisteredStudyCatalog());
    } catch (const InputError& e) {
      throw std::logic_error(std::string("the resolved scenario of a valid one is rejected: ") +
                             e.what());
    }
    return Outcome::kAccepted;
  });
}

Outcome ShortRunTarget(const std::string& bytes) {
  return Classify([&] {
    FuzzInput in = SplitFuzzInput(bytes);
    const std::string file = Sandbox::Get().WriteScenario(in.document);
    Scenario s = LoadScenario(file, in.sets, RegisteredStudyCatalog());
    if (!WithinHarnessBounds(s)) return Outcome::kSkipped;
    if (s.duration > kMaxDuration) {  // cap, keeping any shorter duration the input asks for
      in.sets.push_back("duration=" + std::to_string(kMaxDuration));
      // The metrics window must lie inside the capped run (a window past the end is bad input).
      if (s.metrics_from >= kMaxDuration - s.timestep) in.sets.push_back("metrics.from=0");
      // Disturbances scheduled after the capped end are bad input of the capped run only: the
      // input itself loaded, so it is out of this target's reach, not a finding.
      if (!s.disturbances.empty()) return Outcome::kSkipped;
      s = LoadScenario(file, in.sets, RegisteredStudyCatalog());
    }
    const std::vector<ChildSpec> children = ExpandChildren(s);
    if (!CheapAndContained(s, children)) return Outcome::kSkipped;
    OutputDir out(Sandbox::Get().root() + "/out/run");  // removed when it goes out of scope
    BatchOptions options;
    options.quiet = true;
    ResultTree files;
    RunStudy(s, options, files);
    WriteResultTree(files, out);
    return Outcome::kAccepted;
  });
}

const std::vector<std::string>& ExtremeNumbers() {
  static const std::vector<std::string> numbers = {
      "1e308", "-1e308", "1.7976931348623157e308", "5e-324", "-0", "-0.0", "1e-300",
      "18446744073709551615", "18446744073709551616", "-9223372036854775808",
      "99999999999999999999999999", "2147483648", "4294967296", "1e19"};
  return numbers;
}

namespace {

// The numeric leaves of `v`: their --set path ("controller.kp[1]") and JSON pointer.
struct Leaf {
  std::string path, pointer;
};
void NumericLeaves(const nlohmann::json& v, const Leaf& at, std::vector<Leaf>& out) {
  if (v.is_number()) {
    out.push_back(at);
  } else if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (it.key().find_first_of("~/.[]") != std::string::npos) continue;  // not a --set path
      NumericLeaves(it.value(),
                    {at.path.empty() ? it.key() : at.path + "." + it.key(), at.pointer + "/" + it.key()},
                    out);
    }
  } else if (v.is_array()) {
    for (size_t i = 0; i < v.size(); ++i)
      NumericLeaves(v[i], {at.path + "[" + std::to_string(i) + "]", at.pointer + "/" + std::to_string(i)},
                    out);
  }
}

nlohmann::json Extreme(std::mt19937& pick) {
  const auto& numbers = ExtremeNumbers();
  return nlohmann::json::parse(numbers[pick() % numbers.size()], nullptr, false);
}

}  // namespace

std::string MutateStructure(const std::string& bytes, unsigned seed) {
  using nlohmann::json;
  static const std::string kMarker = "\n--set ";
  const size_t sets_at = bytes.find(kMarker);
  json doc = json::parse(bytes.substr(0, sets_at), nullptr, /*allow_exceptions=*/false,
                         /*ignore_comments=*/true);
  if (doc.is_discarded() || !doc.is_object()) return "";
  std::mt19937 pick(seed);
  std::vector<Leaf> leaves;
  NumericLeaves(doc, {"", ""}, leaves);
  const Leaf leaf = leaves.empty() ? Leaf{"duration", "/duration"} : leaves[pick() % leaves.size()];
  switch (pick() % 5) {
    case 0: {  // a sweep axis over a numeric field, extreme values
      json values = json::array({Extreme(pick), Extreme(pick)});
      doc["sweep"] = {{"axes", json::array({{{"name", "x"}, {"paths", {leaf.path}}, {"values", values}}})}};
      doc.erase("variants");
      break;
    }
    case 1: {  // a sweep whose second combination has no observers
      const json observers = doc.value("observers", json::array({{{"kind", "linear"}}}));
      doc["sweep"] = {{"axes", json::array({{{"name", "o"},
                                             {"paths", {"observers"}},
                                             {"values", json::array({observers, json::array()})}}})}};
      doc.erase("variants");
      break;
    }
    case 2:  // variants, the second without observers
      doc["variants"] = json::array({{{"name", "a"}, {"set", json::object()}},
                                     {{"name", "b"}, {"set", {{"observers", json::array()}}}}});
      doc.erase("sweep");
      break;
    case 3:  // one numeric leaf at an edge
      doc[nlohmann::json::json_pointer(leaf.pointer)] = Extreme(pick);
      break;
    default:  // no observers at all
      doc.erase("observers");
      break;
  }
  return doc.dump(1) + (sets_at == std::string::npos ? "" : bytes.substr(sets_at));
}

}  // namespace armbench::fuzz
