// SPDX-License-Identifier: MIT
#include "scenario/json_path.h"

#include <vector>

#include "core/error.h"
#include "scenario/json_text.h"
#include "scenario/names.h"

namespace armbench {
namespace {

struct Segment {
  std::string key;  // object key; empty for an index segment
  long index = -1;  // array index; -2 = wildcard "*"; -3 = append "+"
};

std::vector<Segment> SplitPath(const std::string& path, const std::string& origin) {
  std::vector<Segment> segs;
  size_t i = 0;
  auto bad = [&](const std::string& why) {
    throw InputError(origin + ": bad path '" + path + "': " + why);
  };
  if (path.empty()) bad("empty");
  while (i < path.size()) {
    if (path[i] == '[') {
      size_t close = path.find(']', i);
      if (close == std::string::npos) bad("missing ']'");
      std::string inner = path.substr(i + 1, close - i - 1);
      Segment s;
      if (inner == "*") {
        s.index = -2;
      } else if (inner == "+") {
        s.index = -3;
      } else {
        if (inner.empty() || inner.find_first_not_of("0123456789") != std::string::npos)
          bad("index '" + inner + "' is not a non-negative integer");
        if (inner.size() > 9) bad("index '" + inner + "' is too large (at most 999999999)");
        s.index = std::stol(inner);
      }
      segs.push_back(s);
      i = close + 1;
      if (i < path.size() && path[i] == '.') ++i;
    } else {
      size_t end = path.find_first_of(".[", i);
      std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
      if (key.empty()) bad("empty field name");
      Segment s;
      if (key == "*")
        s.index = -2;
      else
        s.key = key;
      segs.push_back(s);
      i = end == std::string::npos ? path.size() : end;
      if (i < path.size() && path[i] == '.') ++i;
    }
  }
  return segs;
}

void SetAt(nlohmann::json& node, const std::vector<Segment>& segs, size_t k,
           const nlohmann::json& value, const std::string& done, const std::string& origin) {
  if (k == segs.size()) {
    MergeJson(node, value);
    return;
  }
  const Segment& s = segs[k];
  if (s.index == -2) {
    if (!node.is_array()) throw InputError(origin + ": " + done + ": '*' needs an array here");
    for (size_t j = 0; j < node.size(); ++j)
      SetAt(node[j], segs, k + 1, value, done + "[" + std::to_string(j) + "]", origin);
    return;
  }
  if (s.index == -3) {
    if (node.is_null()) node = nlohmann::json::array();
    if (!node.is_array())
      throw InputError(origin + ": " + done + ": not an array, cannot append [+]");
    node.push_back(nlohmann::json());
    SetAt(node.back(), segs, k + 1, value, done + "[" + std::to_string(node.size() - 1) + "]",
          origin);
    return;
  }
  if (s.index >= 0) {
    if (!node.is_array())
      throw InputError(origin + ": " + done + ": not an array, cannot index [" +
                       std::to_string(s.index) + "]");
    if (static_cast<size_t>(s.index) >= node.size())
      throw InputError(origin + ": " + done + "[" + std::to_string(s.index) +
                       "]: index out of range (" + std::to_string(node.size()) + " elements)");
    SetAt(node[s.index], segs, k + 1, value, done + "[" + std::to_string(s.index) + "]", origin);
    return;
  }
  if (node.is_null()) node = nlohmann::json::object();
  if (!node.is_object())
    throw InputError(origin + ": " + (done.empty() ? s.key : done) +
                     ": not an object, cannot set field '" + s.key + "'");
  if (k + 1 == segs.size() && value.is_null()) {  // null removes the field: its default applies
    node.erase(s.key);
    return;
  }
  SetAt(node[s.key], segs, k + 1, value, done.empty() ? s.key : done + "." + s.key, origin);
}

}  // namespace

void MergeJson(nlohmann::json& target, const nlohmann::json& value) {
  if (!target.is_object() || !value.is_object()) {
    target = value;
    return;
  }
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (it.value().is_null())
      target.erase(it.key());
    else
      MergeJson(target[it.key()], it.value());
  }
}

nlohmann::json MergePatch(const nlohmann::json& from, const nlohmann::json& to) {
  if (!from.is_object() || !to.is_object()) return to;
  nlohmann::json p = nlohmann::json::object();
  for (auto it = from.begin(); it != from.end(); ++it)
    if (!to.contains(it.key())) p[it.key()] = nullptr;
  for (auto it = to.begin(); it != to.end(); ++it) {
    if (!from.contains(it.key()))
      p[it.key()] = it.value();
    else if (from.at(it.key()) != it.value())
      p[it.key()] = MergePatch(from.at(it.key()), it.value());
  }
  return p;
}

std::pair<std::string, nlohmann::json> ParseAssignment(const std::string& text,
                                                       const std::string& origin) {
  if (!IsValidUtf8(text)) throw InputError(origin + ": expected UTF-8 text, got ill-formed bytes");
  size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(origin + ": expected PATH=JSON (e.g. duration=2), got '" + text + "'");
  std::string path = text.substr(0, eq), raw = text.substr(eq + 1);
  if (raw.empty()) throw InputError(origin + ": expected a JSON value after '=' in '" + text + "'");
  std::optional<nlohmann::json> value = TryParseJsonStrict(raw, origin);
  if (!value) return {path, nlohmann::json(raw)};  // a bare word: a string
  return {path, *value};
}

void SetJsonPath(nlohmann::json& doc, const std::string& path, const nlohmann::json& value,
                 const std::string& origin) {
  SetAt(doc, SplitPath(path, origin), 0, value, "", origin);
}

nlohmann::json ObjectAt(const nlohmann::json& doc, const std::string& path, const std::string& file) {
  const nlohmann::json* node = &doc;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? dot : dot - start);
    const std::string here = path.substr(0, dot);
    if (!node->contains(key) || node->at(key).is_null()) return nullptr;
    node = &node->at(key);
    if (!node->is_object())
      throw InputError(file, here, "expected an object, got " + node->dump().substr(0, 60));
    if (dot == std::string::npos) return *node;
    start = dot + 1;
  }
}

}  // namespace armbench
