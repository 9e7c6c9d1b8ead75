// SPDX-License-Identifier: MIT
#include "cli/portable_models.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "scenario/model_files.h"

namespace armbench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The first attribute of an MJCF that makes it depend on other files ("file=..." of include,
// mesh, texture, hfield, skin; meshdir/texturedir/assetdir of compiler), or "" when none.
std::string OtherFileReference(const std::string& xml) {
  const std::string text = std::regex_replace(xml, std::regex("<!--[\\s\\S]*?-->"), "");
  std::smatch m;
  if (std::regex_search(
          text, m, std::regex(R"(\b(file|meshdir|texturedir|assetdir)\s*=\s*("[^"]*"|'[^']*'))")))
    return m.str(0);
  return "";
}

class ModelCopier {
 public:
  explicit ModelCopier(ResultTree& tree) : tree_(tree), dir_("models") {}

  // The copy of `source` under root/models ("" when it is not copied), made at first use.
  std::string CopyOf(const std::string& source) {
    auto it = copies_.find(source);
    if (it != copies_.end()) return it->second;
    std::string& copy = copies_[source];
    const std::string reference = OtherFileReference(ReadText(source));
    if (!reference.empty()) {
      std::fprintf(stderr,
                   "armbench: note: model %s refers to other files (%s); it is not copied into "
                   "the result, whose scenario.json keeps its absolute path (the result reruns "
                   "only where that path exists)\n",
                   source.c_str(), reference.c_str());
      return copy;
    }
    const std::string hash = Sha256OfFile(source, "model");
    std::string name = fs::path(source).filename().string();
    if (names_.count(name) && names_[name] != hash)  // same name, other content
      name = fs::path(name).stem().string() + "-" + hash.substr(0, 12) + ".xml";
    if (!names_.count(name)) {
      tree_.Add((dir_ / name).string(), ReadText(source));
      names_[name] = hash;
    }
    return copy = (dir_ / name).string();
  }

 private:
  ResultTree& tree_;
  fs::path dir_;
  std::map<std::string, std::string> copies_;  // source path -> copy ("" = not copied)
  std::map<std::string, std::string> names_;   // file name under models/ -> its SHA-256
};

}  // namespace

void MakeModelsPortable(ResultTree& tree) {
  std::vector<fs::path> files;
  for (const std::string& name : tree.Names())
    if (fs::path(name).filename() == "scenario.json" && tree.Text(name)) files.push_back(name);
  std::sort(files.begin(), files.end());  // in path order, as a directory walk sorted
  ModelCopier copier(tree);
  for (const fs::path& file : files) {
    std::string& text = *tree.Text(file.string());
    json doc = json::parse(text);
    bool changed = false;
    for (const ModelField& f : ModelFields(doc)) {
      const std::string source = doc.at(f.pointer).get<std::string>();
      if (!fs::path(source).is_absolute()) continue;  // already relative to this file
      const std::string copy = copier.CopyOf(source);
      if (copy.empty()) continue;
      doc[f.pointer] = file.has_parent_path()
                           ? fs::path(copy).lexically_relative(file.parent_path()).generic_string()
                           : fs::path(copy).generic_string();
      changed = true;
    }
    if (!changed) continue;
    text = doc.dump(2) + "\n";
  }
}

}  // namespace armbench
