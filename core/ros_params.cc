// teb_local_planner parameter files (see core/ros_params.h).
#include "core/ros_params.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>

#include "core/file_io.h"
#include "core/json_fields.h"
#include "core/parameters.h"
#include "core/teb_local_planner_table.h"

namespace tebvs {
namespace {

using nlohmann::json;

// A bad key: where ("TebLocalPlannerROS/max_vel_x") and what was expected.
struct RosError {
  std::string where;
  std::string what;
};

[[noreturn]] void Bad(const std::string& where, const std::string& what) {
  throw RosError{where, what};
}

// A scalar as a message shows it, clipped.
std::string Shown(const YAML::Node& n) {
  if (n.IsScalar()) {
    const std::string s = ClipForMessage(n.Scalar(), 40);
    return n.Tag() == "!" ? "string \"" + s + "\"" : s;
  }
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

// A plain (unquoted) scalar: ROS reads a quoted one as a string.
bool Plain(const YAML::Node& n) { return n.IsScalar() && n.Tag() != "!"; }

double ToNumber(const YAML::Node& n, const std::string& where) {
  double v = 0.0;
  if (!Plain(n) || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
    Bad(where, "expected a number, got " + Shown(n));
  return v;
}

double ToValue(const YAML::Node& n, const ParamInfo& p,
               const std::string& where) {
  if (p.type == ParamType::kBool) {
    bool b = false;
    if (!Plain(n) || !YAML::convert<bool>::decode(n, b))
      Bad(where, "expected true or false, got " + Shown(n));
    return b ? 1.0 : 0.0;
  }
  if (p.type == ParamType::kInt) {
    long long i = 0;
    if (!Plain(n) || !YAML::convert<long long>::decode(n, i) ||
        std::llabs(i) > 2000000000LL)
      Bad(where, "expected an integer, got " + Shown(n));
    return static_cast<double>(i);
  }
  return ToNumber(n, where);
}

json ToPoint(const YAML::Node& n, const std::string& where) {
  if (!n.IsSequence() || n.size() != 2)
    Bad(where, "expected [x, y], got " + Shown(n));
  return json::array(
      {ToNumber(n[0], where + "/0"), ToNumber(n[1], where + "/1")});
}

// teb_local_planner's footprint_model (teb_local_planner_ros.cpp,
// getRobotFootprintFromParamServer) as a problem's robot.footprint. The keys
// of the other types are ignored, as teb_local_planner ignores them (its
// tutorial files list them all).
json ToFootprint(const YAML::Node& n, const std::string& where,
                 RosParamsOverlay* out) {
  if (!n.IsMap()) Bad(where, "expected a mapping with a type, got " + Shown(n));
  static const std::set<std::string> kKnown = {
      "type",         "radius",      "line_start",  "line_end", "front_offset",
      "front_radius", "rear_offset", "rear_radius", "vertices"};
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : "?";
    if (key == "is_footprint_dynamic") {
      out->not_applied.emplace_back(
          where + "/" + key,
          TebMappingKindName(TebMappingKind::kNotApplicable));
    } else if (kKnown.count(key) == 0) {
      out->unknown.push_back(where + "/" + ClipForMessage(key, 40));
    }
  }
  const YAML::Node type = n["type"];
  if (!type || !type.IsScalar())
    Bad(where + "/type",
        "expected \"point\", \"circular\", \"line\", \"two_circles\" or "
        "\"polygon\", got " +
            (type ? Shown(type) : std::string("nothing")));
  const std::string t = type.Scalar();
  auto number = [&](const char* key) {
    const YAML::Node v = n[key];
    if (!v) Bad(where + "/" + key, "missing (needed by type \"" + t + "\")");
    return ToNumber(v, where + "/" + key);
  };
  auto point = [&](const char* key) {
    const YAML::Node v = n[key];
    if (!v) Bad(where + "/" + key, "missing (needed by type \"" + t + "\")");
    return ToPoint(v, where + "/" + key);
  };
  if (t == "point") return json{{"type", "point"}};
  if (t == "circular")
    return json{{"type", "circle"}, {"radius", number("radius")}};
  if (t == "line")
    return json{{"type", "line"},
                {"start", point("line_start")},
                {"end", point("line_end")}};
  if (t == "two_circles")
    return json{{"type", "two_circles"},
                {"front_offset", number("front_offset")},
                {"front_radius", number("front_radius")},
                {"rear_offset", number("rear_offset")},
                {"rear_radius", number("rear_radius")}};
  if (t == "polygon") {
    const YAML::Node given = n["vertices"];
    if (!given)
      Bad(where + "/vertices", "missing (needed by type \"polygon\")");
    // ROS also takes the list as a string: "[[0.2, 0.1], ...]".
    YAML::Node v = given;
    if (given.IsScalar()) {
      try {
        v.reset(YAML::Load(given.Scalar()));
      } catch (const YAML::Exception&) {
        Bad(where + "/vertices", "expected a list of [x, y]");
      }
    }
    if (!v.IsSequence())
      Bad(where + "/vertices", "expected a list of [x, y], got " + Shown(v));
    if (v.size() > ProblemLimits::kMaxFootprintVertices)
      Bad(where + "/vertices",
          "at most " + std::to_string(ProblemLimits::kMaxFootprintVertices) +
              " vertices");
    json vertices = json::array();
    for (size_t i = 0; i < v.size(); ++i)
      vertices.push_back(
          ToPoint(v[i], where + "/vertices/" + std::to_string(i)));
    return json{{"type", "polygon"}, {"vertices", vertices}};
  }
  Bad(where + "/type",
      "expected \"point\", \"circular\", \"line\", \"two_circles\" or "
      "\"polygon\", got " +
          Shown(type));
}

void Read(const YAML::Node& root, RosParamsOverlay* out) {
  if (!root.IsMap())
    Bad("", "expected a mapping of teb_local_planner parameters, got " +
                Shown(root));
  // (Nodes are references: assigning one to another would change the tree.)
  const YAML::Node nested = root["TebLocalPlannerROS"];
  const YAML::Node params = nested ? nested : root;
  std::string ns;
  if (nested) {
    if (!nested.IsMap())
      Bad("TebLocalPlannerROS",
          "expected a mapping of parameters, got " + Shown(nested));
    ns = "TebLocalPlannerROS/";
    for (auto it = root.begin(); it != root.end(); ++it) {
      const std::string key = it->first.IsScalar() ? it->first.Scalar() : "?";
      if (key != "TebLocalPlannerROS")
        out->unknown.push_back(ClipForMessage(key, 40) +
                               " (outside TebLocalPlannerROS)");
    }
  }
  std::set<std::string> seen;
  PlannerConfig scratch;
  for (auto it = params.begin(); it != params.end(); ++it) {
    if (!it->first.IsScalar()) Bad(ns, "expected parameter names as keys");
    const std::string key = it->first.Scalar();
    const std::string where = ns + ClipForMessage(key, 40);
    if (!seen.insert(key).second) Bad(where, "given twice");
    const TebMappingRow* row = FindTebField(key);
    if (row == nullptr) {
      out->unknown.push_back(ClipForMessage(key, 40));
      continue;
    }
    // A copy (a node is a handle): `it->second` lives in a proxy that dies at
    // the end of this statement (ASan: stack-use-after-scope).
    const YAML::Node v = it->second;
    if (row->kind == TebMappingKind::kFootprint) {
      (*out).problem["robot"]["footprint"] = ToFootprint(v, where, out);
      out->origins.emplace_back("/robot/footprint", out->file + ": " + where);
      continue;
    }
    if (row->kind != TebMappingKind::kSame &&
        row->kind != TebMappingKind::kRenamed) {
      out->not_applied.emplace_back(key, TebMappingKindName(row->kind));
      continue;
    }
    const ParamInfo& p = *FindParameter(row->tebvs);
    const double value = ToValue(v, p, where);
    // teb_local_planner disables the look-ahead with 0 or less.
    if (key == "max_global_plan_lookahead_dist" && value <= 0.0) {
      out->not_applied.emplace_back(key, "disabled (<= 0)");
      continue;
    }
    if (Status s = SetParameter(p, value, where, &scratch); !s.ok())
      Bad(where, s.message().substr(where.size() + 2));
    const json jv = p.type == ParamType::kBool  ? json(value != 0.0)
                    : p.type == ParamType::kInt ? json(static_cast<int>(value))
                                                : json(value);
    // The scenario's simulation section may nest (/simulation/perception/X);
    // a problem file has no simulation section and ignores those.
    const std::string path = p.Path();
    if (path.rfind("/simulation/", 0) == 0)
      out->simulation[json::json_pointer(path.substr(11))] = jv;
    else
      out->problem[json::json_pointer(path)] = jv;
    out->origins.emplace_back(p.Path(), out->file + ": " + where);
  }
  // teb_local_planner plans car-like with a turning radius, omni with a
  // lateral velocity (its kinematics edges follow them).
  const json& robot = out->problem.value("robot", json::object());
  const char* kinematics = nullptr;
  if (robot.value("min_turning_radius", 0.0) > 0.0)
    kinematics = "car_like";
  else if (robot.value("max_vel_y", 0.0) > 0.0)
    kinematics = "omni";
  if (kinematics != nullptr) {
    out->problem["robot"]["kinematics"] = kinematics;
    out->origins.emplace_back(
        "/robot/kinematics",
        out->file + ": " + ns +
            (kinematics[0] == 'c' ? "min_turning_radius" : "max_vel_y"));
  }
}

// Whether `path` is `prefix` or below it.
bool Under(const std::string& path, const std::string& prefix) {
  return path.rfind(prefix, 0) == 0 &&
         (path.size() == prefix.size() || path[prefix.size()] == '/' ||
          path[prefix.size()] == ':');
}

}  // namespace

const char* TebMappingKindName(TebMappingKind kind) {
  switch (kind) {
    case TebMappingKind::kSame:
      return "same";
    case TebMappingKind::kRenamed:
      return "renamed";
    case TebMappingKind::kReplaced:
      return "replaced";
    case TebMappingKind::kNotApplicable:
      return "not applicable";
    case TebMappingKind::kNotYetBuilt:
      return "not yet built (issue 20)";
    case TebMappingKind::kHomotopy:
      return "homotopy classes (issue 19)";
    case TebMappingKind::kFootprint:
      return "footprint";
  }
  return "?";
}

const std::vector<TebMappingRow>& TebLocalPlannerMapping() {
#define TEBVS_TEB_ROW(group, field, kind, tebvs, note) \
  TebMappingRow{#group, #field, TebMappingKind::kind, tebvs, note},
  static const std::vector<TebMappingRow> kRows = {
      TEBVS_TEB_LOCAL_PLANNER_FIELDS(TEBVS_TEB_ROW)};
#undef TEBVS_TEB_ROW
  return kRows;
}

const TebMappingRow* FindTebField(std::string_view field) {
  for (const TebMappingRow& r : TebLocalPlannerMapping()) {
    if (field == r.field) return &r;
  }
  return nullptr;
}

StatusOr<RosParamsOverlay> ParseRosParams(const std::string& text,
                                          const std::string& file) {
  RosParamsOverlay out;
  out.file = file;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return InvalidArgumentError(file + ": invalid YAML: " + e.what());
  }
  try {
    Read(root, &out);
  } catch (const RosError& e) {
    return InvalidArgumentError(
        file + ": " + (e.where.empty() ? "" : e.where + ": ") + e.what);
  } catch (const YAML::Exception& e) {
    return InvalidArgumentError(file + ": invalid YAML: " + e.what());
  }
  return out;
}

StatusOr<RosParamsOverlay> LoadRosParams(const std::string& path) {
  StatusOr<std::string> text = ReadFileLimited(path, kMaxJsonFileBytes);
  if (!text.ok()) return text.status();
  return ParseRosParams(*text, path);
}

std::string RosParamsReport(const RosParamsOverlay& o) {
  if (o.not_applied.empty() && o.unknown.empty()) return "";
  // Grouped by kind, in the order of first appearance.
  std::vector<std::pair<std::string, std::string>> groups;
  for (const auto& [key, kind] : o.not_applied) {
    auto g = groups.begin();
    while (g != groups.end() && g->first != kind) ++g;
    if (g == groups.end())
      groups.emplace_back(kind, key);
    else
      g->second += ", " + key;
  }
  std::string unknown;
  for (const std::string& k : o.unknown)
    unknown += (unknown.empty() ? "" : ", ") + k;
  if (!unknown.empty()) groups.emplace_back("unknown", unknown);
  std::string s = o.file +
                  ": not applied (docs/parameters.md, "
                  "teb_local_planner mapping): ";
  for (size_t i = 0; i < groups.size(); ++i)
    s += (i ? "; " : "") + groups[i].first + ": " + groups[i].second;
  return s;
}

void MergeMissing(const json& from, json* to) {
  for (auto it = from.begin(); it != from.end(); ++it) {
    auto t = to->find(it.key());
    if (t == to->end()) {
      (*to)[it.key()] = *it;
    } else if (t->is_object() && it->is_object()) {
      // A section key by key; a value in it (a footprint) whole.
      for (auto k = it->begin(); k != it->end(); ++k) {
        if (!t->contains(k.key())) (*t)[k.key()] = *k;
      }
    }
  }
}

std::string WithRosOrigin(const std::string& message,
                          const RosParamsOverlay& overlay,
                          const std::string& prefix) {
  if (message.empty() || message[0] != '/') return message;
  const std::string path = message.substr(0, message.find(':'));
  for (const auto& [p, origin] : overlay.origins) {
    if (Under(path, prefix + p)) return message + " (from " + origin + ")";
  }
  return message;
}

namespace {

// Whether the problem object `problem` names its robot's kinematics itself.
bool NamesKinematics(const json& problem) {
  if (!problem.is_object()) return false;
  const auto r = problem.find("robot");
  return r != problem.end() && r->is_object() && r->contains("kinematics");
}

// The YAML's kinematics guess (min_turning_radius > 0: car-like, max_vel_y >
// 0: omni), redone on the merged robot section, so that the JSON's own values
// win over the YAML's: a JSON min_turning_radius of 0 keeps the robot
// diff-drive. A kinematics the JSON names is kept as it is.
void ReinferKinematics(const RosParamsOverlay& used, bool named,
                       json* problem) {
  if (named) return;
  const auto yaml_robot = used.problem.find("robot");
  if (yaml_robot == used.problem.end() || !yaml_robot->contains("kinematics"))
    return;
  const auto r = problem->find("robot");
  if (r == problem->end() || !r->is_object()) return;
  auto positive = [&](const char* key) {
    const auto it = r->find(key);
    return it != r->end() && it->is_number() && it->get<double>() > 0.0;
  };
  if (positive("min_turning_radius")) {
    (*r)["kinematics"] = "car_like";
  } else if (positive("max_vel_y")) {
    (*r)["kinematics"] = "omni";
  } else {
    r->erase("kinematics");
  }
}

}  // namespace

json ApplyRosParams(const json& doc, const std::string& base_dir, bool scenario,
                    RosParamsContext* ctx) {
  using json_fields::Fail;
  json_fields::Object(doc, "");
  const auto key = doc.find("ros_params");
  std::string own;
  if (key != doc.end()) {
    own = json_fields::String(*key, "/ros_params");
    if (own.empty())
      Fail("/ros_params", "expected a file name, got an empty string");
  }
  if (ctx->flag == nullptr && own.empty()) return doc;
  RosParamsOverlay* used = ctx->used;
  if (ctx->flag != nullptr) {
    *used = *ctx->flag;
  } else {
    const std::string path =
        (own[0] == '/' || base_dir.empty()) ? own : base_dir + "/" + own;
    StatusOr<RosParamsOverlay> o = LoadRosParams(path);
    if (!o.ok()) Fail("/ros_params", o.status().message());
    *used = std::move(o).value();
  }
  ctx->applied = true;
  // The flag's file is checked where it is read (its messages name it alone).
  if (ctx->strict && ctx->flag == nullptr) {
    const std::string report = RosParamsReport(*used);
    if (!report.empty()) Fail("/ros_params", "strict: " + report);
  }
  json out = doc;
  out.erase("ros_params");
  if (!scenario) {
    const bool named = NamesKinematics(out);
    MergeMissing(used->problem, &out);
    ReinferKinematics(*used, named, &out);
    return out;
  }
  if (auto p = out.find("problem"); p != out.end() && p->is_object()) {
    const bool named = NamesKinematics(*p);
    MergeMissing(used->problem, &*p);
    ReinferKinematics(*used, named, &*p);
  }
  if (!used->simulation.empty()) {
    if (auto s = out.find("simulation"); s == out.end())
      out["simulation"] = used->simulation;
    else if (s->is_object())
      MergeMissing(used->simulation, &*s);
  }
  return out;
}

Status LoadRosParamsFlagFile(const RosParamsOptions& options,
                             std::optional<RosParamsOverlay>* flag) {
  if (options.file.empty()) return Status::Ok();
  StatusOr<RosParamsOverlay> o = LoadRosParams(options.file);
  if (!o.ok()) return o.status();
  if (options.strict) {
    if (std::string report = RosParamsReport(*o); !report.empty())
      return InvalidArgumentError("strict: " + report);
  }
  *flag = std::move(o).value();
  return Status::Ok();
}

void ReportRosParams(const RosParamsContext& ctx,
                     const RosParamsOptions& options) {
  if (!ctx.applied) return;
  if (options.files_read != nullptr)
    options.files_read->push_back(ctx.used->file);
  const std::string report = RosParamsReport(*ctx.used);
  if (!report.empty() && options.warnings != nullptr)
    options.warnings->push_back(report);
}

}  // namespace tebvs
