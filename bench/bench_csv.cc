// SPDX-License-Identifier: MIT
// Throughput of writing timeseries.csv (MB/s of CSV text), on the record of a real er3_table2
// run (2 s, 2000 rows x 85 columns: the digits of real states, not of round test numbers):
//   to /dev/null   formatting and the write calls alone;
//   to a file      plus the kernel's page cache (the file is rewritten each iteration).
//   build/bench/bench_csv            (or tools/bench.sh for every benchmark)
#include <benchmark/benchmark.h>
#include "build_info.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <string>

#include "runner/csv_writer.h"
#include "runner/runner.h"
#include "scenario/scenario.h"
#include "studies/study.h"

namespace armbench {
namespace {

const Record& Er3Record() {
  static const Record record = [] {
    PreparedRun run =
        PrepareRun(LoadScenario(std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/er3_table2.json",
                                {"duration=2"}, RegisteredStudyCatalog()));
    return ExecuteRun(run).record;
  }();
  return record;
}

long FileSize(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0 ? static_cast<long>(st.st_size) : 0;
}

void BM_WriteTimeseriesCsv(benchmark::State& state, const std::string& target) {
  const Record& r = Er3Record();
  const std::string scratch = "/tmp/armbench_bench_csv_" + std::to_string(getpid());
  const std::string file = scratch + ".csv", sized = scratch + "_size.csv";
  const std::string path = target == "file" ? file : "/dev/null";
  long bytes = 0;
  for (auto _ : state) {
    WriteTimeseriesCsv(r, 1, path);
    state.PauseTiming();
    // /dev/null has no size: take the text's size from a file written once.
    if (bytes == 0) {
      if (target != "file") WriteTimeseriesCsv(r, 1, sized);
      bytes = FileSize(target == "file" ? file : sized);
    }
    state.ResumeTiming();
  }
  state.SetBytesProcessed(bytes * state.iterations());
  state.counters["rows"] = static_cast<double>(r.rows);
  state.counters["cols"] = r.layout.cols;
  std::remove(file.c_str());
  std::remove(sized.c_str());
}
BENCHMARK_CAPTURE(BM_WriteTimeseriesCsv, dev_null, std::string("null"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_WriteTimeseriesCsv, file, std::string("file"))->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace armbench

BENCHMARK_MAIN();
