// SPDX-License-Identifier: MIT
// timeseries.csv: a header row and every `every`-th row of the record, each number in the
// shortest form that round-trips exactly (std::to_chars), written through a 1 MiB buffer with
// write(2). Throws std::runtime_error naming the file when opening, a write or the close fails.
#pragma once

#include <string>

#include "runner/record.h"

namespace armbench {

void WriteTimeseriesCsv(const Record& record, int every, const std::string& path);

}  // namespace armbench
