// The shared JSON field readers (see core/json_fields.h).
#include "core/json_fields.h"

#include <cmath>

#include "core/parameters.h"

namespace tebvs::json_fields {
namespace {

std::string Join(std::initializer_list<const char*> names) {
  std::string out;
  for (const char* n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

}  // namespace

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw JsonError{path.empty() ? "/" : path, what};
}

std::string Describe(const json& v) {
  switch (v.type()) {
    case json::value_t::string:
      return "string " + ClipForMessage(v.dump());
    case json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    case json::value_t::null:
      return "null";
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return FormatNumber(v.get<double>());
    default:
      return "an unsupported value";
  }
}

const json& Object(const json& v, const std::string& path) {
  if (!v.is_object()) Fail(path, "expected an object, got " + Describe(v));
  return v;
}

void CheckKeys(const json& obj, const std::string& path,
               std::initializer_list<const char*> allowed) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool known = false;
    for (const char* a : allowed) known = known || it.key() == a;
    if (!known)
      Fail(path + "/" + ClipForMessage(it.key(), 40),
           "unknown key (expected one of: " + Join(allowed) + ")");
  }
}

const json& Require(const json& obj, const char* key, const std::string& path) {
  auto it = obj.find(key);
  if (it == obj.end()) Fail(path + "/" + key, "missing required field");
  return *it;
}

double Number(const json& v, const std::string& path) {
  if (!v.is_number()) Fail(path, "expected a number, got " + Describe(v));
  const double d = v.get<double>();
  if (!std::isfinite(d)) Fail(path, "expected a finite number");
  return d;
}

double OptionalNumber(const json& obj, const char* key, const std::string& path,
                      double dflt) {
  auto it = obj.find(key);
  return it == obj.end() ? dflt : Number(*it, path + "/" + key);
}

int Integer(const json& v, const std::string& path) {
  const double d = Number(v, path);
  if (d != std::floor(d) || std::abs(d) > 2e9) {
    Fail(path, "expected an integer, got " + Describe(v));
  }
  return static_cast<int>(d);
}

std::string String(const json& v, const std::string& path) {
  if (!v.is_string()) Fail(path, "expected a string, got " + Describe(v));
  return v.get<std::string>();
}

Vec2 Point(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 2)
    Fail(path, "expected [x, y], got " + Describe(v));
  return {Number(v[0], path + "/0"), Number(v[1], path + "/1")};
}

std::vector<Vec2> Points(const json& v, const std::string& path,
                         size_t min_count, const char* what, size_t max_count,
                         const char* max_what) {
  if (!v.is_array())
    Fail(path, "expected an array of [x, y], got " + Describe(v));
  // Counted before anything is read (ValidateProblem checks the same).
  if (v.size() > max_count)
    Fail(path, "at most " + std::to_string(max_count) + " " + max_what +
                   " (docs/formats.md, Limits), got " +
                   std::to_string(v.size()));
  if (v.size() < min_count) {
    Fail(path, "expected at least " + std::to_string(min_count) + " " + what +
                   ", got " + std::to_string(v.size()));
  }
  std::vector<Vec2> out;
  out.reserve(v.size());
  for (size_t i = 0; i < v.size(); ++i)
    out.push_back(Point(v[i], path + "/" + std::to_string(i)));
  return out;
}

void ReadSection(const json& obj, const char* section, const std::string& path,
                 std::initializer_list<const char*> extra,
                 PlannerConfig* config) {
  Object(obj, path);
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string key_path = path + "/" + ClipForMessage(it.key(), 40);
    bool handled = false;
    for (const char* e : extra) handled = handled || it.key() == e;
    if (handled) continue;
    const ParamInfo* p = FindParameter(section, it.key());
    if (p == nullptr) {
      std::string names;
      for (const ParamInfo& q : Parameters()) {
        if (std::string(q.section) == section)
          names += (names.empty() ? "" : ", ") + std::string(q.name);
      }
      for (const char* e : extra) names += ", " + std::string(e);
      Fail(key_path, "unknown key (expected one of: " + names + ")");
    }
    double value = 0.0;
    if (p->type == ParamType::kBool) {
      if (!it->is_boolean())
        Fail(key_path, "expected true or false, got " + Describe(*it));
      value = it->get<bool>() ? 1.0 : 0.0;
    } else {
      value = Number(*it, key_path);
    }
    Status s = SetParameter(*p, value, key_path, config);
    if (!s.ok())
      throw JsonError{key_path, s.message().substr(key_path.size() + 2)};
  }
}

std::string ChoiceName(const ChoiceInfo& c, const json& v,
                       const std::string& path) {
  const std::string name = String(v, path);
  if (!c.Allows(name))
    Fail(path, "expected " + c.ExpectedText(true) + ", got " + Describe(v));
  return name;
}

void ReadChoice(const ChoiceInfo& c, const json& v, Problem* problem) {
  const std::string path = c.path;
  std::vector<std::string> names;
  if (c.kind == ChoiceKind::kOne) {
    names.push_back(ChoiceName(c, v, path));
  } else {
    if (!v.is_array()) {
      const std::string noun = c.noun != nullptr ? c.noun : "";
      // "a constraint family": "an array of constraint family names".
      const std::string what =
          noun.empty() ? "names" : noun.substr(noun.find(' ') + 1) + " names";
      Fail(path, "expected an array of " + what + ", got " + Describe(v));
    }
    for (size_t i = 0; i < v.size(); ++i)
      names.push_back(ChoiceName(c, v[i], path + "/" + std::to_string(i)));
  }
  c.set(names, problem);
}

void ReadChoiceKey(const json& obj, const char* key, const char* name,
                   Problem* problem) {
  if (auto it = obj.find(key); it != obj.end())
    ReadChoice(*FindChoice(name), *it, problem);
}

}  // namespace tebvs::json_fields
