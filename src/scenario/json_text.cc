// SPDX-License-Identifier: MIT
#include "scenario/json_text.h"

#include <set>
#include <vector>

#include "core/error.h"
#include "scenario/names.h"

namespace armbench {
using nlohmann::json;

namespace {

// Thrown from inside the parser callback; turned into an InputError by the caller.
struct StrictnessViolation {
  std::string path;  // the field path where it happened ("" at the top level)
  std::string what;
};

// Where the parser is: one frame per open object or array.
struct NestingFrame {
  bool array = false;
  long next_index = 0;  // arrays: the index of the next element
  std::string key;      // objects: the last key read
};

std::string PathOf(const std::vector<NestingFrame>& stack) {
  std::string path;
  for (const NestingFrame& f : stack) {
    if (f.array)
      path += "[" + std::to_string(f.next_index - 1) + "]";
    else if (!f.key.empty())
      path += (path.empty() ? "" : ".") + f.key;
  }
  return path;
}

json Parse(const std::string& text, bool allow_exceptions) {
  std::vector<std::set<std::string>> keys;  // one set per open object
  std::vector<NestingFrame> stack;
  json::parser_callback_t check = [&](int depth, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    const bool starts = event == E::object_start || event == E::array_start;
    if ((starts || event == E::value) && !stack.empty() && stack.back().array)
      ++stack.back().next_index;
    if (depth > kMaxJsonDepth)
      throw StrictnessViolation{PathOf(stack),
                                "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels"};
    if (starts) stack.push_back({event == E::array_start, 0, ""});
    if ((event == E::object_end || event == E::array_end) && !stack.empty()) stack.pop_back();
    if (event == E::object_start) keys.emplace_back();
    if (event == E::object_end && !keys.empty()) keys.pop_back();
    if (event == E::key && !stack.empty()) stack.back().key = parsed.get<std::string>();
    if (event == E::key && !keys.empty() && !keys.back().insert(parsed.get<std::string>()).second)
      throw StrictnessViolation{
          PathOf(stack), "duplicate key \"" + parsed.get<std::string>() + "\" in one object"};
    return true;
  };
  return json::parse(text, check, allow_exceptions, /*ignore_comments=*/true);
}

// "<origin>: <path>: invalid JSON: <what>" (no path at the top level).
InputError Violation(const std::string& origin, const StrictnessViolation& v) {
  return InputError(origin + (v.path.empty() ? "" : ": " + v.path) + ": invalid JSON: " + v.what);
}

}  // namespace

json ParseJsonStrict(const std::string& text, const std::string& origin) {
  try {
    return Parse(text, true);
  } catch (const StrictnessViolation& v) {
    throw Violation(origin, v);
  } catch (const json::exception& e) {
    // "[json.exception.parse_error.101] parse error at line 1, column 9: ..." without the tag,
    // and without bytes that would break the one-line message.
    std::string what = e.what();
    const size_t tag = what.find("] ");
    if (tag != std::string::npos) what = what.substr(tag + 2);
    for (char& c : what)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    throw InputError(origin + ": invalid JSON: " + what);
  }
}

std::optional<json> TryParseJsonStrict(const std::string& text, const std::string& origin) {
  try {
    json v = Parse(text, false);
    if (v.is_discarded()) return std::nullopt;
    return v;
  } catch (const StrictnessViolation& v) {
    throw Violation(origin, v);
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

}  // namespace armbench
