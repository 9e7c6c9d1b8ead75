// timeseries.csv: a header row and every `every`-th row of the record, each number in the
// shortest form that round-trips exactly (std::to_chars).
#pragma once

#include <string>

#include "runner/record.h"

namespace armbench {

void WriteTimeseriesCsv(const Record& record, int every, const std::string& path);

}  // namespace armbench
