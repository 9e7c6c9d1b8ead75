// SPDX-License-Identifier: MIT
#include "studies/result_tables.h"

#include "studies/study.h"

namespace armbench {

std::vector<figures::ResultTable> StudyTables(const nlohmann::json& metrics) {
  std::vector<figures::ResultTable> tables;
  for (const StudyInfo& s : StudyRegistry())
    if (s.tables) s.tables(metrics, tables);
  return tables;
}

void AddTableFiles(const nlohmann::json& metrics, ResultTree& out) {
  for (const figures::ResultTable& t : StudyTables(metrics)) {
    out.Add("tables/" + t.id + ".csv", figures::TableCsv(t));
    out.Add("tables/" + t.id + ".tex", figures::TableLatex(t));
  }
}

}  // namespace armbench
