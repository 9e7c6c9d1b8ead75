// SPDX-License-Identifier: MIT
#include "runner/result_tree.h"

#include "runner/csv_writer.h"

namespace armbench {

void ResultTree::Add(const std::string& name, std::string content) {
  std::lock_guard<std::mutex> lock(mutex_);
  files_[name] = Entry{std::move(content), nullptr, 1};
}

void ResultTree::AddTimeseries(const std::string& name, std::shared_ptr<const Record> record,
                               int every) {
  std::lock_guard<std::mutex> lock(mutex_);
  files_[name] = Entry{std::string(), std::move(record), every};
}

std::string* ResultTree::Text(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = files_.find(name);
  return it == files_.end() || it->second.record ? nullptr : &it->second.text;
}

std::vector<std::string> ResultTree::Names() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> names;
  for (const auto& [name, entry] : files_) names.push_back(name);
  return names;
}

void WriteResultTree(const ResultTree& tree, const OutputDir& out) {
  std::lock_guard<std::mutex> lock(tree.mutex_);
  for (const auto& [name, entry] : tree.files_) {
    if (entry.record)
      WriteTimeseriesCsv(*entry.record, entry.every, out.Path(name));
    else
      out.WriteText(name, entry.text);
  }
}

}  // namespace armbench
