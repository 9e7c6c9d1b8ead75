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
  std::string what;
};

json Parse(const std::string& text, bool allow_exceptions) {
  std::vector<std::set<std::string>> keys;  // one set per open object
  json::parser_callback_t check = [&keys](int depth, json::parse_event_t event, json& parsed) {
    if (depth > kMaxJsonDepth)
      throw StrictnessViolation{"nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels"};
    if (event == json::parse_event_t::object_start) keys.emplace_back();
    if (event == json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
    if (event == json::parse_event_t::key && !keys.empty() &&
        !keys.back().insert(parsed.get<std::string>()).second)
      throw StrictnessViolation{"duplicate key \"" + parsed.get<std::string>() +
                                "\" in one object"};
    return true;
  };
  return json::parse(text, check, allow_exceptions, /*ignore_comments=*/true);
}

}  // namespace

json ParseJsonStrict(const std::string& text, const std::string& origin) {
  try {
    return Parse(text, true);
  } catch (const StrictnessViolation& v) {
    throw InputError(origin + ": invalid JSON: " + v.what);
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
    throw InputError(origin + ": invalid JSON: " + v.what);
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

}  // namespace armbench
