// SPDX-License-Identifier: MIT
#include "studies/controller/robustness/controller_robustness.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "core/error.h"
#include "runner/batch.h"
#include "runner/ensemble.h"
#include "runner/parallel_for.h"
#include "runner/runner.h"
#include "stats/summary.h"
#include "studies/controller/claim_rules.h"
#include "studies/controller/regulation_measures.h"

namespace armbench::robustness {
using nlohmann::json;

namespace {

// ---- the choices --------------------------------------------------------------------------

const std::vector<std::string>& SyncMeasures() {
  static const std::vector<std::string> m{"settling spread", "peak |E| (11)", "integral |E| (11)",
                                          "|E| enters the band", "integral |eps| (12)"};
  return m;
}
const std::vector<std::string>& TorqueInstants() {
  static const std::vector<std::string> m{"peaks over the run", "at SOFPD+S's peak instant"};
  return m;
}

struct ClaimSpec {
  const char* id;
  const char* claim;
  bool band, sync, torque;  // the axes its rule depends on
};
const std::vector<ClaimSpec>& ClaimSpecs() {
  static const std::vector<ClaimSpec> c{
      {"C2", "LOPD+S needs more than about twice the SOFPD+S torque and exceeds tau_max", false,
       false, true},
      {"C3", "SOFPD+S brings all joints to q_d together", true, false, false},
      {"C4", "SOPD+ is slower and less synchronized than SOFPD+S", true, true, false},
      {"C5", "SOPD+S reaches q_d later than SOFPD+S", true, false, false},
      {"C6", "SOFPD+ is slower or less synchronized than SOFPD+S with the same gains", true, true,
       false}};
  return c;
}
const char* Needs(const std::string& id) {
  return id == "C2"   ? "lopd_s"
         : id == "C4" ? "sopd"
         : id == "C5" ? "sopd_s"
         : id == "C6" ? "sofpd"
                      : "sofpd_s";
}

struct Choice {
  int band = 0, sync = 0, torque = 0;  // 0 = the study's own
};

std::vector<Choice> ChoicesOf(const ClaimSpec& c, const std::vector<SettleBand>& bands) {
  const int nb = c.band ? static_cast<int>(bands.size()) : 1;
  const int ns = c.sync ? static_cast<int>(SyncMeasures().size()) : 1;
  const int nt = c.torque ? static_cast<int>(TorqueInstants().size()) : 1;
  std::vector<Choice> v;
  for (int b = 0; b < nb; ++b)
    for (int s = 0; s < ns; ++s)
      for (int t = 0; t < nt; ++t) v.push_back({b, s, t});
  return v;
}

std::string Label(const ClaimSpec& c, const Choice& x, const std::vector<SettleBand>& bands) {
  std::string s;
  if (c.band) s += "band " + bands[x.band].label;
  if (c.sync) s += (s.empty() ? "" : ", ") + std::string("sync ") + SyncMeasures()[x.sync];
  if (c.torque) s += (s.empty() ? "" : ", ") + std::string("torque ") + TorqueInstants()[x.torque];
  return s;
}

// ---- one replicate: every controller's measures ---------------------------------------------

struct Member {
  bool ok = false;
  json measures;            // RegulationMeasures over the bands of the robustness
  std::vector<double> tau;  // |tau_cmd|, rows x n (kept for lopd_s and sofpd_s only)
  std::vector<double> tau_max;
  long rows = 0;
  int n = 0;
  std::string failure;  // RunFailed message when !ok
};

// Less synchronized by measure `sync` at band `band` (null = never in band = worst).
json SyncValue(const Member& m, int band, int sync) {
  const json& b = m.measures["bands"][band];
  auto max_of = [](const json& v) {
    double x = 0;
    for (const auto& e : v) x = std::max(x, e.get<double>());
    return x;
  };
  switch (sync) {
    case 0:
      return b["settling_spread"];
    case 1:
      return max_of(m.measures["sync_error_max"]);
    case 2: {
      double s = 0;
      for (const auto& e : m.measures["sync_error_iae"]) s += e.get<double>();
      return s;
    }
    case 3:
      return b["sync_error_settle_all"];
    default: {
      double s = 0;
      for (const auto& e : m.measures["coupled_error_iae"]) s += e.get<double>();
      return s;
    }
  }
}
json SlowestOf(const Member& m, int band) { return m.measures["bands"][band]["settling_time_all"]; }

std::string Formatted(const json& v, const char* fmt = "%.3f") {
  if (v.is_null()) return "never";
  char buf[48];
  std::snprintf(buf, sizeof(buf), fmt, v.get<double>());
  return buf;
}

struct ScoredChoice {
  bool holds = false;
  std::string ours;
  json parts = json::object();  // the rule's parts (slower, less_synchronized, ratios)
};

// C2 under `torque`: the LOPD+S / SOFPD+S ratio per joint, of the peaks over the run or at the
// row of SOFPD+S's peak |tau_i|; with LOPD+S above tau_max on some joint.
ScoredChoice ScoreC2(const Member& L, const Member& S, int torque) {
  ScoredChoice r;
  bool twice = true, exceeds = false;
  json ratios = json::array();
  for (int j = 0; j < S.n; ++j) {
    long k_peak = 0;
    double peak_S = 0, peak_L = 0;
    for (long k = 0; k < S.rows; ++k)
      if (S.tau[k * S.n + j] > peak_S) peak_S = S.tau[k * S.n + j], k_peak = k;
    for (long k = 0; k < L.rows; ++k) peak_L = std::max(peak_L, L.tau[k * L.n + j]);
    const double a = torque == 0 ? peak_L : L.tau[std::min(k_peak, L.rows - 1) * L.n + j];
    const double ratio = peak_S > 0 ? a / peak_S : INFINITY;
    twice = twice && ratio >= claim_rules::kC2TorqueFactor;
    exceeds = exceeds || peak_L > L.tau_max[j];
    ratios.push_back(ratio);
    r.ours += (j ? " " : "ratio ") + Formatted(json(ratio), "%.2f");
  }
  r.parts = {{"ratio", ratios}, {"lopd_s_exceeds_tau_max", exceeds}};
  r.holds = twice && exceeds;
  return r;
}

ScoredChoice Score(const std::string& id, const std::map<std::string, Member>& by_kind,
                   const Choice& x) {
  ScoredChoice r;
  auto get = [&](const char* kind) -> const Member* {
    auto it = by_kind.find(kind);
    return it == by_kind.end() || !it->second.ok ? nullptr : &it->second;
  };
  const Member* S = get("sofpd_s");
  const Member* other = get(Needs(id));
  if (!S || !other) {
    r.ours = "a run failed";
    return r;
  }
  if (id == "C2") return ScoreC2(*other, *S, x.torque);
  if (id == "C3") {
    const json& b = S->measures["bands"][x.band];
    r.holds = claim_rules::SettlesTogether(b["settling_spread"], b["settling_time_all"]);
    r.ours =
        "spread " + Formatted(b["settling_spread"]) + " s, allowed " +
        (b["settling_time_all"].is_null() ? std::string("-")
                                          : Formatted(json(claim_rules::kC3SpreadFraction *
                                                           b["settling_time_all"].get<double>()))) +
        " s";
    return r;
  }
  const bool slower = claim_rules::Worse(SlowestOf(*other, x.band), SlowestOf(*S, x.band));
  r.ours = "all by " + Formatted(SlowestOf(*other, x.band)) + " vs " +
           Formatted(SlowestOf(*S, x.band)) + " s";
  r.parts["slower"] = slower;
  if (id == "C5") {
    r.holds = slower;
    return r;
  }
  const json a = SyncValue(*other, x.band, x.sync), b = SyncValue(*S, x.band, x.sync);
  const bool less = claim_rules::Worse(a, b);
  r.parts["less_synchronized"] = less;
  r.parts["sync"] = {a, b};
  r.ours += "; sync " + Formatted(a) + " vs " + Formatted(b);
  r.holds = id == "C4" ? slower && less : slower || less;
  return r;
}

std::map<std::string, Member> RunReplicate(const std::vector<Scenario>& children,
                                           const std::vector<SettleBand>& bands) {
  std::map<std::string, Member> by_kind;
  for (const Scenario& c : children) {
    Member m;
    m.n = c.n;
    try {
      PreparedRun run = PrepareRun(c);
      const RunOutput o = ExecuteRun(run);
      m.measures =
          RegulationMeasures::Of(o.record, c.timestep, bands, claim_rules::kCoupledErrorLambda);
      m.tau_max.assign(run.layout.tau_max.data(), run.layout.tau_max.data() + c.n);
      const std::string& kind = c.controller.kind;
      if (kind == "lopd_s" || kind == "sofpd_s") {
        m.rows = o.record.rows;
        m.tau.resize(static_cast<size_t>(m.rows) * c.n);
        for (long k = 0; k < m.rows; ++k)
          for (int j = 0; j < c.n; ++j)
            m.tau[k * c.n + j] = std::fabs(o.record.At(k, o.record.layout.tau_cmd + j));
      }
      m.ok = true;
    } catch (const RunFailed& e) {
      m.ok = false;  // its claims do not hold on this replicate; the failure is reported
      m.failure = e.what();
    }
    by_kind.emplace(c.controller.kind, std::move(m));
  }
  return by_kind;
}

// One choice of one claim: its verdict over the replicates (a point estimate for single runs).
json ChoiceEntry(const ClaimSpec& c, const Choice& choice, const std::vector<SettleBand>& band_list,
                 const std::vector<std::vector<std::vector<ScoredChoice>>>& scored, size_t ci,
                 size_t x, bool draws) {
  json e{{"label", Label(c, choice, band_list)}};
  if (c.band) e["band"] = band_list[choice.band].label;
  if (c.sync) e["sync"] = SyncMeasures()[choice.sync];
  if (c.torque) e["torque"] = TorqueInstants()[choice.torque];
  std::string verdict;
  const int R = static_cast<int>(scored.size());
  if (!draws) {
    const ScoredChoice& one = scored[0][ci][x];
    verdict = one.holds ? "reproduced" : "not reproduced";
    e["ours"] = one.ours;
    e["parts"] = one.parts;
  } else {
    int holds = 0;
    json failing = json::array();
    for (int k = 0; k < R; ++k) {
      if (scored[k][ci][x].holds)
        ++holds;
      else
        failing.push_back(k + 1);
    }
    const stats::Interval w = stats::WilsonInterval(holds, R);
    verdict = claim_rules::DrawsVerdict(holds, R, w.high);
    e["holds"] = holds;
    e["draws"] = R;
    e["fraction"] = w.estimate;
    e["wilson95"] = {w.low, w.high};
    e["ours"] = std::to_string(holds) + " of " + std::to_string(R) + " draws";
    if (!failing.empty()) e["first_failing_replicate"] = failing[0];
  }
  e["verdict"] = verdict;
  return e;
}

// One claim under every choice of its axes: whether its verdict survives them all, with the
// lines of the text report. Adds 1 to `surviving` when it does.
json ClaimRobustness(const ClaimSpec& c, const std::vector<SettleBand>& band_list,
                     const std::vector<std::vector<std::vector<ScoredChoice>>>& scored, size_t ci,
                     bool draws, std::string& text, int& surviving) {
  const std::vector<Choice> choices = ChoicesOf(c, band_list);
  json entries = json::array();
  std::vector<std::string> verdicts;
  for (size_t x = 0; x < choices.size(); ++x) {
    const json e = ChoiceEntry(c, choices[x], band_list, scored, ci, x, draws);
    verdicts.push_back(e["verdict"].get<std::string>());
    entries.push_back(e);
  }
  std::string changed;
  int same = 0;
  for (size_t x = 0; x < verdicts.size(); ++x) {
    same += verdicts[x] == verdicts[0];
    if (verdicts[x] != verdicts[0])
      changed +=
          (changed.empty() ? "" : "; ") + Label(c, choices[x], band_list) + ": " + verdicts[x];
  }
  const bool survives = same == static_cast<int>(verdicts.size());
  surviving += survives;
  json axes = json::array();
  if (c.band) axes.push_back("band");
  if (c.sync) axes.push_back("sync");
  if (c.torque) axes.push_back("torque");
  char buf[640];
  text += std::string("\n") + c.id + " " + c.claim + "\n";
  for (const json& e : entries) {
    std::snprintf(buf, sizeof(buf), "  %-48s %-15s %s\n", e["label"].get<std::string>().c_str(),
                  e["verdict"].get<std::string>().c_str(), e["ours"].get<std::string>().c_str());
    text += buf;
  }
  std::snprintf(buf, sizeof(buf),
                "  => %s (the study's choice: %s; same verdict under %d of %zu)\n",
                survives ? "survives every choice" : "does NOT survive every choice",
                verdicts[0].c_str(), same, verdicts.size());
  text += buf;
  return {{"id", c.id},
          {"claim", c.claim},
          {"axes", axes},
          {"committed", verdicts[0]},
          {"choices", entries},
          {"same_as_committed", same},
          {"of", verdicts.size()},
          {"survives", survives},
          {"changed_under", changed}};
}

// The axes, the rule and the mode of the result, before its claims.
json RobustnessHeader(bool draws, int R, const std::vector<SettleBand>& band_list) {
  json bands = json::array();
  for (const SettleBand& b : band_list) bands.push_back(b.label);
  return {{"mode", draws ? "setpoint draws" : "single runs"},
          {"replicates", R},
          {"axes",
           {{"band", bands},
            {"sync", SyncMeasures()},
            {"torque", TorqueInstants()},
            {"coupled_error_lambda", claim_rules::kCoupledErrorLambda}}},
          {"rule",
           std::string("each claim scored under every choice of the axes its rule depends on, on "
                       "the same runs; the first choice of each axis is the study's own. ") +
               (draws ? "Per choice the study's draws verdict: reproduced = holds on every "
                        "draw, contradicted = the 95% Wilson interval of the fraction lies "
                        "below 1/2, else undecided."
                      : "One run per controller: each verdict is a point estimate.") +
               " A claim survives when its verdict is the same under every choice."}};
}

std::string RobustnessIntro(const Scenario& s, bool draws, int R,
                            const std::vector<SettleBand>& band_list) {
  return "Robustness of the controller claims of " + s.name + " (" +
         (draws ? std::to_string(R) + " setpoint draws"
                : std::string("one run per controller: point estimates")) +
         ") to the choices the paper leaves open:\n  band: settling within " + band_list[0].label +
         " of |e_i(0)| (the study's), " + band_list[1].label + ", " + band_list[2].label +
         " of |e_i(0)|, or 1e-2, 1e-3 rad\n"
         "  sync: settling spread (the study's); peak |E|, integral |E| (sum over joints), time\n"
         "        |E| enters the band, with E = T e of eq. (11); integral |eps| of eq. (12), "
         "lambda " +
         Formatted(json(claim_rules::kCoupledErrorLambda), "%g") +
         "\n  torque (C2): peaks over the run (the study's), or LOPD+S at the row of SOFPD+S's "
         "peak |tau_i|\nC1 and S depend on none of these choices.\n";
}

}  // namespace

void CheckControllerRobustnessScenario(const Scenario& s) {
  bool has = false;
  for (const ChildSpec& c : ExpandChildren(s))
    has = has || ChildScenario(s, c).controller.kind == "sofpd_s";
  if (!has)
    throw InputError(s.file, "variants",
                     "robustness of the controller claims needs a variant with controller "
                     "sofpd_s (the claims compare against it)");
}

std::string ControllerRobustness(const Scenario& s, int jobs, json& result) {
  CheckControllerRobustnessScenario(s);
  std::vector<Scenario> children;
  for (const ChildSpec& c : ExpandChildren(s)) children.push_back(ChildScenario(s, c));
  const bool draws = s.ensemble;
  // The study's own band first: the scenario's metrics.settle_tolerance (an override counts).
  const std::vector<SettleBand> band_list = SettleBands(s.settle_tolerance);
  const std::vector<Replicate> reps = draws ? ExpandReplicates(s) : std::vector<Replicate>(1);
  std::map<std::string, bool> present;
  for (const Scenario& c : children) present[c.controller.kind] = true;
  std::vector<const ClaimSpec*> claims;
  for (const ClaimSpec& c : ClaimSpecs())
    if (present.count(Needs(c.id))) claims.push_back(&c);

  // scored[replicate][claim][choice]
  std::vector<std::vector<std::vector<ScoredChoice>>> scored(reps.size());
  std::vector<std::vector<std::string>> failures(reps.size());  // "<kind>: <message>"
  ParallelFor(reps.size(), jobs, [&](size_t k) {
    std::vector<Scenario> members;
    for (const Scenario& c : children) members.push_back(draws ? ReplicateScenario(c, reps[k]) : c);
    const std::map<std::string, Member> by_kind = RunReplicate(members, band_list);
    for (const auto& [kind, m] : by_kind)
      if (!m.ok) failures[k].push_back(kind + ": " + m.failure);
    for (const ClaimSpec* c : claims) {
      std::vector<ScoredChoice> v;
      for (const Choice& x : ChoicesOf(*c, band_list)) v.push_back(Score(c->id, by_kind, x));
      scored[k].push_back(std::move(v));
    }
  });

  const int R = static_cast<int>(reps.size());
  result = RobustnessHeader(draws, R, band_list);
  std::string text = RobustnessIntro(s, draws, R, band_list);
  json out_claims = json::array();
  int surviving = 0;
  for (size_t ci = 0; ci < claims.size(); ++ci)
    out_claims.push_back(
        ClaimRobustness(*claims[ci], band_list, scored, ci, draws, text, surviving));
  result["claims"] = out_claims;
  result["surviving"] = surviving;
  // A failed run is never dropped: named here, and its claims count as not holding.
  json failed = json::array();
  for (int k = 0; k < R; ++k)
    for (const std::string& f : failures[k]) {
      failed.push_back({{"replicate", k + 1}, {"failure", f}});
      text += "FAILED run (replicate " + std::to_string(k + 1) + ") " + f + "\n";
    }
  result["failed_runs"] = failed;
  char buf[640];
  std::snprintf(buf, sizeof(buf), "\n%d of %zu claims survive every choice.\n", surviving,
                claims.size());
  text += buf;
  return text;
}

StudyProcedure ControllerRobustnessCommand(const Scenario& s, const RobustnessRequest& r) {
  if (r.seeds > 0)
    throw InputError(s.file, "--seeds",
                     "a controller-study scenario scores its own runs (variants, and the draws of "
                     "ensemble.setpoints); --seeds applies to the observer study only");
  CheckControllerRobustnessScenario(s);
  return [s, jobs = r.jobs, quiet = r.quiet](json& result) {
    if (!quiet)
      std::fprintf(stderr,
                   "armbench: robustness: controller claims under settling band x "
                   "synchronization measure x torque instants...\n");
    StudyCommandResult out{ControllerRobustness(s, jobs, result)};
    // Every run's verdicts are written; a run that failed makes the command fail (exit 3).
    out.runs_failed = !result["failed_runs"].empty();
    return out;
  };
}

}  // namespace armbench::robustness
