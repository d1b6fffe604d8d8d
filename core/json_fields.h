// The field readers that the JSON documents tebvs reads share (problems in
// core/problem_json.cc, scenarios in sim/scenario_json.cc): typed values with
// the JSON path of a bad one, unknown keys refused, the parameter sections of
// the registry (core/parameters.h), and the two entry points that turn a
// thrown JsonError into a Status. Internal: includes nlohmann_json.
#ifndef TEBVS_CORE_JSON_FIELDS_H_
#define TEBVS_CORE_JSON_FIELDS_H_

#include <cstddef>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/file_io.h"
#include "core/options.h"
#include "core/parameters.h"
#include "core/problem.h"
#include "core/status.h"
#include "core/strict_json.h"
#include "core/validate.h"

namespace tebvs {
struct RosParamsContext;  // core/ros_params.h
}  // namespace tebvs

namespace tebvs::json_fields {

using nlohmann::json;

// A bad field: its JSON path ("/" for the root) and what was expected. Thrown
// by the readers below, caught by ParseDocument.
struct JsonError {
  std::string path;
  std::string what;
};

[[noreturn]] void Fail(const std::string& path, const std::string& what);

// A value as a message shows it: "string \"x\"", "true", "an object", "1.5".
std::string Describe(const json& v);

// `v` itself; fails unless it is an object.
const json& Object(const json& v, const std::string& path);
// Fails at the first key of `obj` not in `allowed`.
void CheckKeys(const json& obj, const std::string& path,
               std::initializer_list<const char*> allowed);
// obj[key]; fails when it is missing.
const json& Require(const json& obj, const char* key, const std::string& path);

double Number(const json& v, const std::string& path);  // finite
double OptionalNumber(const json& obj, const char* key, const std::string& path,
                      double dflt);
int Integer(const json& v, const std::string& path);  // whole, |v| <= 2e9
std::string String(const json& v, const std::string& path);
Vec2 Point(const json& v, const std::string& path);  // [x, y]
// An array of [x, y], from `min_count` (`what` names them) to `max_count`
// (`max_what`) points; counted before any is read.
std::vector<Vec2> Points(const json& v, const std::string& path,
                         size_t min_count, const char* what,
                         size_t max_count = ProblemLimits::kMaxPathPoints,
                         const char* max_what = "points");

// Reads the registered parameters of one section into `config`; `extra` are
// the keys handled elsewhere.
void ReadSection(const json& obj, const char* section, const std::string& path,
                 std::initializer_list<const char*> extra,
                 PlannerConfig* config);

// One value of the name option `c` (core/parameters.h) found at `path`: a
// string among c.values, else "<path>: expected one of \"a\", \"b\", ..., got
// <v>".
std::string ChoiceName(const ChoiceInfo& c, const json& v,
                       const std::string& path);
// Reads the name option `c` from its value `v` (at c.path: a string, or for a
// list an array of strings) into `problem`.
void ReadChoice(const ChoiceInfo& c, const json& v, Problem* problem);
// ReadChoice of the row named `name`, when `obj` has the key `key`.
void ReadChoiceKey(const json& obj, const char* key, const char* name,
                   Problem* problem);

// A problem object, not validated (core/problem_json.cc): for ParseProblem and
// for documents that hold a problem (a scenario's "problem"). With `ros`, its
// teb_local_planner parameter file ("ros_params", or the context's flag file)
// is applied first (core/ros_params.h); without, a "ros_params" key is
// refused (a scenario's sits at its root).
Problem ReadProblem(const json& root, const std::string& base_dir,
                    RosParamsContext* ros = nullptr);

// Parses `text` as JSON and reads it with `read` (which throws JsonError
// for a bad field); `what` names the document in other errors.
template <typename T, typename Read>
StatusOr<T> ParseDocument(const std::string& text, const char* what,
                          Read read) {
  json root;
  if (Status s = ParseStrictJson(text, &root); !s.ok()) return s;
  try {
    return read(root);
  } catch (const JsonError& e) {
    return InvalidArgumentError(e.path + ": " + e.what);
  } catch (const json::exception& e) {
    return InvalidArgumentError(std::string("invalid ") + what + ": " +
                                StripJsonExceptionPrefix(e.what()));
  }
}

// Reads `path` and parses it with `parse(text, its folder)`; every message
// gets the file name in front.
template <typename T, typename Parse>
StatusOr<T> LoadFile(const std::string& path, Parse parse) {
  StatusOr<std::string> text = ReadFileLimited(path, kMaxJsonFileBytes);
  if (!text.ok()) return text.status();
  const size_t slash = path.find_last_of('/');
  const std::string dir =
      slash == std::string::npos ? "." : path.substr(0, slash);
  StatusOr<T> parsed = parse(*text, dir);
  if (!parsed.ok())
    return Status(parsed.status().code(),
                  path + ": " + parsed.status().message());
  return parsed;
}

}  // namespace tebvs::json_fields

#endif  // TEBVS_CORE_JSON_FIELDS_H_
