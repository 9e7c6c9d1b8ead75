// SPDX-License-Identifier: MIT
#include "scenario/model_files.h"

#include <openssl/evp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.h"

namespace armbench {
using nlohmann::json;

std::string Sha256OfFile(const std::string& path, const std::string& origin) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in && !in.eof()) throw InputError(origin + ": cannot read model '" + path + "'");
  return Sha256Hex(bytes);
}

std::string Sha256Hex(const std::string& bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  ARMBENCH_DEMAND(EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr) == 1);
  static const char* kHex = "0123456789abcdef";
  std::string hex;
  for (unsigned int i = 0; i < len; ++i) {
    hex += kHex[md[i] >> 4];
    hex += kHex[md[i] & 15];
  }
  return hex;
}

std::vector<ModelField> ModelFields(const json& doc) {
  std::vector<ModelField> fields;
  auto add = [&](const std::string& path, const std::string& pointer) {
    const json::json_pointer p(pointer);
    if (doc.contains(p) && doc.at(p).is_string() && !doc.at(p).get<std::string>().empty())
      fields.push_back({path, p});
  };
  if (!doc.is_object()) return fields;
  add("model", "/model");
  add("controller.nominal.model", "/controller/nominal/model");
  if (doc.contains("observers") && doc["observers"].is_array())
    for (size_t i = 0; i < doc["observers"].size(); ++i)
      add("observers[" + std::to_string(i) + "].nominal.model",
          "/observers/" + std::to_string(i) + "/nominal/model");
  return fields;
}

namespace {

// The resolved path of a model field of `s` (as ModelFields names them); "" when none.
std::string ResolvedModelPath(const Scenario& s, const std::string& field) {
  if (field == "model") return s.model;
  if (field == "controller.nominal.model") return s.controller.nominal.model;
  for (size_t i = 0; i < s.observers.size(); ++i)
    if (field == "observers[" + std::to_string(i) + "].nominal.model")
      return s.observers[i].nominal.model;
  return "";
}

}  // namespace

json ModelHashes(const Scenario& s) {
  json hashes = json::object();
  auto add = [&](const std::string& field) {
    const std::string path = ResolvedModelPath(s, field);
    if (!path.empty()) hashes[field] = Sha256OfFile(path, s.file + ": " + field);
  };
  add("model");
  add("controller.nominal.model");
  for (size_t i = 0; i < s.observers.size(); ++i)
    add("observers[" + std::to_string(i) + "].nominal.model");
  return hashes;
}

void WarnIfModelsChanged(const Scenario& s) {
  const json::json_pointer where("/provenance/model_sha256");
  if (!s.raw.contains(where) || !s.raw.at(where).is_object()) return;
  // The document as the file has it, to tell a recorded model from one the user overrode.
  std::ifstream in(s.file);
  const json as_read = json::parse(in, nullptr, /*allow_exceptions=*/false, true);
  for (const ModelField& f : ModelFields(as_read)) {
    const json recorded = s.raw.at(where).value(f.path, json());
    if (!recorded.is_string() || !s.raw.contains(f.pointer) ||
        s.raw.at(f.pointer) != as_read.at(f.pointer))
      continue;
    const std::string path = ResolvedModelPath(s, f.path);
    if (path.empty()) continue;
    const std::string now = Sha256OfFile(path, s.file + ": " + f.path);
    if (now != recorded.get<std::string>())
      std::fprintf(stderr,
                   "armbench: warning: %s: %s: model %s changed since this result was made "
                   "(sha256 %.12s..., recorded %.12s...); the rerun may not reproduce it\n",
                   s.file.c_str(), f.path.c_str(), path.c_str(), now.c_str(),
                   recorded.get<std::string>().c_str());
  }
}

json PluginHashes(const Scenario& s) {
  json out = json::array();
  if (!s.plugins) return out;
  for (const auto& lib : s.plugins->libraries())
    out.push_back({{"path", lib->path},
                   {"sha256", Sha256OfFile(lib->path, s.file + ": plugin")},
                   {"version", lib->version}});
  return out;
}

void WarnIfPluginsChanged(const Scenario& s) {
  const json::json_pointer where("/provenance/plugins");
  if (!s.raw.contains(where) || !s.raw.at(where).is_array()) return;
  for (const json& rec : s.raw.at(where)) {
    if (!rec.is_object() || !rec.value("path", json()).is_string() ||
        !rec.value("sha256", json()).is_string())
      continue;
    const std::string path = rec["path"].get<std::string>();
    const std::string recorded = rec["sha256"].get<std::string>();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) continue;  // not loaded by this rerun
    const std::string now = Sha256OfFile(path, s.file + ": provenance.plugins");
    if (now != recorded)
      std::fprintf(stderr,
                   "armbench: warning: %s: plugin %s changed since this result was made "
                   "(sha256 %.12s..., recorded %.12s...); the rerun may not reproduce it\n",
                   s.file.c_str(), path.c_str(), now.c_str(), recorded.c_str());
  }
}

}  // namespace armbench
