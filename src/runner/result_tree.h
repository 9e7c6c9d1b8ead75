// SPDX-License-Identifier: MIT
// The files of one result directory, built in memory while the scenario runs (by the engine,
// the study and the CLI) and written at once by WriteResultTree, the one writer of a result
// directory: every file through OutputDir (into its private temporary, every write checked),
// then the caller commits the directory atomically (OutputDir::Commit).
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "runner/output_dir.h"
#include "runner/record.h"

namespace armbench {

class ResultTree {
 public:
  // A file with this content (relative name, no '.'/'..' components); replaces one of that
  // name. Safe to call from several threads.
  void Add(const std::string& name, std::string content);
  // timeseries.csv of a record (runner/csv_writer.h), formatted when written.
  void AddTimeseries(const std::string& name, std::shared_ptr<const Record> record, int every);
  // The content of a text file of the tree, or nullptr.
  std::string* Text(const std::string& name);
  std::vector<std::string> Names() const;

 private:
  friend void WriteResultTree(const ResultTree& tree, const OutputDir& out);
  struct Entry {
    std::string text;
    std::shared_ptr<const Record> record;  // non-null: a time series
    int every = 1;
  };
  mutable std::mutex mutex_;
  std::map<std::string, Entry> files_;
};

// Writes every file of `tree` into `out` (not committed). Throws WriteFailed naming the file.
void WriteResultTree(const ResultTree& tree, const OutputDir& out);

}  // namespace armbench
