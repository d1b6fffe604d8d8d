// Strict JSON parsing for every document tebvs reads (problems, scenarios,
// sweep rows): no NUL byte (nlohmann's parser stops at one and ignores the
// rest), no key twice in one object (the last would win silently), at most
// kMaxJsonDepth nested arrays and objects (deeper values overflow the stack
// of recursive code such as dump()). Internal: includes nlohmann_json.
#ifndef TEBVS_CORE_STRICT_JSON_H_
#define TEBVS_CORE_STRICT_JSON_H_

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/file_io.h"
#include "core/status.h"

namespace tebvs {

inline constexpr int kMaxJsonDepth = 64;

namespace strict_json_internal {

struct Reject {
  std::string message;
};

// One open array or object while parsing, for duplicate keys and the path.
struct Frame {
  bool object = false;
  std::set<std::string> keys;
  std::string key;  // the current member's key
  long index = -1;  // the current element's index
};

inline std::string PathOf(const std::vector<Frame>& stack) {
  std::string path;
  for (const Frame& f : stack) {
    if (f.object && !f.key.empty()) path += "/" + f.key;
    if (!f.object && f.index >= 0) path += "/" + std::to_string(f.index);
  }
  return path.empty() ? "/" : path;
}

}  // namespace strict_json_internal

// Parses `text` into `out` (nlohmann::json or ordered_json). Messages:
// "invalid JSON: ...", "/a/b: key \"k\" appears twice", "/a/b: nested deeper
// than 64 levels".
template <typename Json>
Status ParseStrictJson(const std::string& text, Json* out) {
  using strict_json_internal::Frame;
  using strict_json_internal::PathOf;
  using strict_json_internal::Reject;
  const size_t nul = text.find('\0');
  if (nul != std::string::npos)
    return InvalidArgumentError("invalid JSON: a NUL byte at offset " +
                                std::to_string(nul));
  std::vector<Frame> stack;
  // An element of an array starts: count it.
  auto element = [&stack] {
    if (!stack.empty() && !stack.back().object) ++stack.back().index;
  };
  using Event = typename Json::parse_event_t;
  typename Json::parser_callback_t cb = [&](int, Event event, Json& parsed) {
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        element();
        if (static_cast<int>(stack.size()) >= kMaxJsonDepth)
          throw Reject{PathOf(stack) + ": nested deeper than " +
                       std::to_string(kMaxJsonDepth) + " levels"};
        stack.push_back(Frame{event == Event::object_start, {}, {}, -1});
        break;
      case Event::key: {
        Frame& f = stack.back();
        f.key = parsed.template get<std::string>();
        if (!f.keys.insert(f.key).second)
          throw Reject{PathOf(stack) + ": key \"" + ClipForMessage(f.key, 40) +
                       "\" appears twice in one object"};
        break;
      }
      case Event::object_end:
      case Event::array_end:
        if (!stack.empty()) stack.pop_back();
        break;
      case Event::value:
        element();
        break;
    }
    return true;
  };
  try {
    *out = Json::parse(text, cb);
  } catch (const Reject& r) {
    return InvalidArgumentError(r.message);
  } catch (const typename Json::exception& e) {
    const std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at ..." -> "parse error
    // at ...".
    const size_t close = what.find("] ");
    return InvalidArgumentError("invalid JSON: " + (close != std::string::npos
                                                        ? what.substr(close + 2)
                                                        : what));
  }
  return Status::Ok();
}

}  // namespace tebvs

#endif  // TEBVS_CORE_STRICT_JSON_H_
