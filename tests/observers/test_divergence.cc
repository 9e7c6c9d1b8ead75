// SPDX-License-Identifier: MIT
// An observer that blows up is reported as "diverged at t = X s": no number of it in any table
// or metrics.json figure, its claims "diverged", the run and the other observers going on.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "build_info.h"

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_support.h"
#include "observers/registry.h"

namespace armbench::test_divergence {
namespace {

using armbench::testing::CliResult;
using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using armbench::testing::WriteFile;
using nlohmann::json;
using ::testing::HasSubstr;

const std::string kEr3 = "scenarios/er3_table2.json";

json Er3Scenario() {
  json doc = json::parse(ReadFile(kEr3));
  doc["model"] = std::string(ARMBENCH_SOURCE_DIR) + "/models/er3.xml";
  doc["duration"] = 0.6;
  return doc;
}

// Every number in a metrics.json is finite (nlohmann writes Inf and NaN as null: none may be).
void ExpectNoNull(const json& j, const std::string& path) {
  if (j.is_null()) ADD_FAILURE() << path << " is null";
  if (j.is_structured())
    for (auto it = j.begin(); it != j.end(); ++it)
      ExpectNoNull(it.value(), path + "/" + (j.is_object() ? it.key() : "#"));
}

// The STSMO with k3 = 1e308 beside the linear and momentum observers: it used to run to exit 0
// with a 250-digit max error, `inf` RMS and `-inf%` improvements in Table 2.
TEST(Divergence, StsmoBesideOthers) {
  ScratchDir dir;
  CliResult r = RunArmbench("run " + kEr3 +
                            " --set duration=0.6 --set 'observers[1].k3=1e308' "
                            "--out " +
                            (dir / "out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json m = json::parse(ReadFile(dir / "out/metrics.json"));
  ASSERT_TRUE(m["observers"]["stsmo"].contains("diverged_at_s")) << m["observers"].dump();
  EXPECT_FALSE(m["observers"]["stsmo"].contains("tau_error_max"));
  for (const char* calm : {"linear", "momentum"}) {
    EXPECT_FALSE(m["observers"][calm].contains("diverged_at_s")) << calm;
    EXPECT_LT(m["observers"][calm]["tau_error_max"][0].get<double>(), 1e3) << calm;
  }
  EXPECT_FALSE(m.contains("table2"));
  ASSERT_TRUE(m.contains("table2_diverged"));
  for (const auto& c : m["table2_diverged"]["claims"]) EXPECT_EQ(c["verdict"], "diverged");
  ExpectNoNull(m, "metrics.json");
  const std::string src = ARMBENCH_SOURCE_DIR;
  EXPECT_EQ(std::system(("/usr/bin/python3 " + src + "/tests/validate_metrics_schema.py " + src +
                         "/docs/metrics.schema.json top:" + (dir / "out/metrics.json"))
                            .c_str()),
            0)
      << "metrics.json does not match docs/metrics.schema.json";
  const std::string report = ReadFile(dir / "out/report.txt");
  EXPECT_THAT(report, HasSubstr("stsmo: diverged at t = "));
  EXPECT_THAT(report, ::testing::Not(HasSubstr("inf")));
  std::istringstream lines(report);
  for (std::string line; std::getline(lines, line);) EXPECT_LT(line.size(), 400u) << line;
}

// Each observer family (from the registry) fed sensor garbage (10 rad angle noise): the run
// ends with exit 0, and the observer either diverged (reported, no figures) or has finite
// figures; metrics.json holds no Inf or NaN (null). It used to fail the whole run (exit 3).
TEST(Divergence, EveryFamilyReportedOrFinite) {
  for (const ObserverInfo& info : ObserverRegistry()) {
    SCOPED_TRACE(info.name);
    ScratchDir dir;
    json doc = Er3Scenario();
    doc.erase("report");
    doc.erase("pair");
    doc["observers"] = json::array({{{"kind", info.name}, {"id", "wild"}}});
    doc["sensors"]["position"]["noise_std"] = 10.0;
    WriteFile(dir / "x.json", doc.dump());
    CliResult r = RunArmbench("run " + (dir / "x.json") + " --out " + (dir / "out"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json m = json::parse(ReadFile(dir / "out/metrics.json"));
    ExpectNoNull(m, "metrics.json");
    const json& o = m["observers"]["wild"];
    if (o.contains("diverged_at_s")) {
      EXPECT_FALSE(o.contains("tau_error_max"));
      EXPECT_GE(o["diverged_at_s"].get<double>(), 0.0);
    } else {
      EXPECT_LT(o["tau_error_max"][0].get<double>(), 1e5);
    }
  }
}

}  // namespace
}  // namespace armbench::test_divergence
