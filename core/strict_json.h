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
    if (f.object && !f.key.empty()) path += "/" + ClipForMessage(f.key, 40);
    if (!f.object && f.index >= 0) path += "/" + std::to_string(f.index);
  }
  return path.empty() ? "/" : ClipForMessage(path, 200);
}

// nlohmann's DOM builder with the checks added. (Its callback parser would do
// the same but is quadratic on arrays of objects: 60 s for 10^6 obstacles.)
template <typename Json>
class StrictSax : public nlohmann::detail::json_sax_dom_parser<Json> {
  using Base = nlohmann::detail::json_sax_dom_parser<Json>;

 public:
  explicit StrictSax(Json* out) : Base(*out, true) {}
  bool null() { return Element() && Base::null(); }
  bool boolean(bool v) { return Element() && Base::boolean(v); }
  bool number_integer(typename Json::number_integer_t v) {
    return Element() && Base::number_integer(v);
  }
  bool number_unsigned(typename Json::number_unsigned_t v) {
    return Element() && Base::number_unsigned(v);
  }
  bool number_float(typename Json::number_float_t v,
                    const typename Json::string_t& s) {
    return Element() && Base::number_float(v, s);
  }
  bool string(typename Json::string_t& v) {
    return Element() && Base::string(v);
  }
  bool binary(typename Json::binary_t& v) {
    return Element() && Base::binary(v);
  }
  bool start_object(std::size_t n) {
    return Open(true) && Base::start_object(n);
  }
  bool key(typename Json::string_t& k) {
    Frame& f = stack_.back();
    f.key = k;
    if (!f.keys.insert(k).second)
      throw Reject{PathOf(stack_) + ": key \"" + ClipForMessage(k, 40) +
                   "\" appears twice in one object"};
    return Base::key(k);
  }
  bool end_object() {
    stack_.pop_back();
    return Base::end_object();
  }
  bool start_array(std::size_t n) {
    return Open(false) && Base::start_array(n);
  }
  bool end_array() {
    stack_.pop_back();
    return Base::end_array();
  }

 private:
  // An element of an array starts: count it.
  bool Element() {
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().index;
    return true;
  }
  bool Open(bool object) {
    Element();
    if (static_cast<int>(stack_.size()) >= kMaxJsonDepth)
      throw Reject{PathOf(stack_) + ": nested deeper than " +
                   std::to_string(kMaxJsonDepth) + " levels"};
    stack_.push_back(Frame{object, {}, {}, -1});
    return true;
  }
  std::vector<Frame> stack_;
};

}  // namespace strict_json_internal

// "[json.exception.parse_error.101] parse error at ..." -> "parse error at
// ...": nlohmann's messages without their exception tag.
inline std::string StripJsonExceptionPrefix(const std::string& what) {
  const size_t close = what.find("] ");
  return !what.empty() && what[0] == '[' && close != std::string::npos
             ? what.substr(close + 2)
             : what;
}

// Parses `text` into `out` (nlohmann::json or ordered_json). Messages:
// "invalid JSON: ...", "/a/b: key \"k\" appears twice in one object",
// "/a/b: nested deeper than 64 levels".
template <typename Json>
Status ParseStrictJson(const std::string& text, Json* out) {
  const size_t nul = text.find('\0');
  if (nul != std::string::npos)
    return InvalidArgumentError("invalid JSON: a NUL byte at offset " +
                                std::to_string(nul));
  try {
    Json parsed;
    strict_json_internal::StrictSax<Json> sax(&parsed);
    Json::sax_parse(text, &sax);
    *out = std::move(parsed);
  } catch (const strict_json_internal::Reject& r) {
    return InvalidArgumentError(r.message);
  } catch (const typename Json::exception& e) {
    // nlohmann quotes what it read last: clipped (a 100 kB token otherwise).
    return InvalidArgumentError(
        "invalid JSON: " +
        ClipForMessage(StripJsonExceptionPrefix(e.what()), 200));
  }
  return Status::Ok();
}

}  // namespace tebvs

#endif  // TEBVS_CORE_STRICT_JSON_H_
