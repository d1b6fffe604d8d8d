// A stand-in for a different nlohmann_json release that the consumer bundles
// (its "99.0.0"): an unrelated nlohmann::json, and a
// nlohmann::json_abi_v3_11_2::detail::exception::name with the mangled name of
// Debian's 3.11.2 but another body (defined in main.cc). If libtebvs.so
// exported its copy of nlohmann_json, the dynamic linker would bind the
// library's calls to this program's definition (the program exports its
// symbols) and the library's JSON error messages would carry this program's
// marker; cmake/tebvs.map keeps the library's copy local.
#ifndef CONSUMER_NLOHMANN_JSON_HPP_
#define CONSUMER_NLOHMANN_JSON_HPP_

#include <exception>
#include <map>
#include <string>

#define NLOHMANN_JSON_VERSION_MAJOR 99
#define NLOHMANN_JSON_VERSION_MINOR 0
#define NLOHMANN_JSON_VERSION_PATCH 0

namespace nlohmann {
inline namespace json_abi_v3_11_2 {
namespace detail {
class exception : public std::exception {
 public:
  const char* what() const noexcept override { return "stub exception"; }
  // Defined by the program (main.cc), not inline.
  static std::string name(const std::string& ename, int id_);
};
}  // namespace detail

// Not the real basic_json: a flat string map.
class json {
 public:
  std::string& operator[](const std::string& key) { return members_[key]; }
  std::string dump() const {
    std::string out = "{";
    for (const auto& [k, v] : members_)
      out += (out.size() > 1 ? "," : "") + ("\"" + k + "\":\"" + v + "\"");
    return out + "}";
  }

 private:
  std::map<std::string, std::string> members_;
};
}  // namespace json_abi_v3_11_2
}  // namespace nlohmann

#endif  // CONSUMER_NLOHMANN_JSON_HPP_
