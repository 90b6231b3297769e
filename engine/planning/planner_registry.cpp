#include <mbm/error.h>
#include <mbm/log.h>
#include <mbm/planning.h>
#include <mbm/yaml.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/planners/cforest/CForest.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "batch_rrt_connect.h"
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/rrt/pRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sbl/pSBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <functional>

namespace mbm {

namespace og = ompl::geometric;
namespace ob = ompl::base;

namespace {

using Allocator = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <class P>
Allocator make() {
  return [](const ob::SpaceInformationPtr& si) { return std::make_shared<P>(si); };
}

// Every geometric planner of OMPL 1.5 that plans from a start to a goal in one state space, and
// mbm's own.
// Left out: TSRRT and VFRRT (need a task space or a vector field), XXL (needs a
// decomposition), QRRT (a hierarchy of spaces), Lightning and Thunder (experience databases).
const std::map<std::string, Allocator>& allocators() {
  static const std::map<std::string, Allocator> table = {
      {"ABITstar", make<og::ABITstar>()},   {"AITstar", make<og::AITstar>()},
      {"BFMT", make<og::BFMT>()},           {"BiEST", make<og::BiEST>()},
      {"BiRLRT", make<og::BiRLRT>()},       {"BiTRRT", make<og::BiTRRT>()},
      {"BITstar", make<og::BITstar>()},     {"BKPIECE1", make<og::BKPIECE1>()},
      {"CForest", make<og::CForest>()},     {"EST", make<og::EST>()},
      {"FMT", make<og::FMT>()},             {"InformedRRTstar", make<og::InformedRRTstar>()},
      {"KPIECE1", make<og::KPIECE1>()},     {"LazyLBTRRT", make<og::LazyLBTRRT>()},
      {"LazyPRM", make<og::LazyPRM>()},     {"LazyPRMstar", make<og::LazyPRMstar>()},
      {"LazyRRT", make<og::LazyRRT>()},     {"LBKPIECE1", make<og::LBKPIECE1>()},
      {"LBTRRT", make<og::LBTRRT>()},       {"PDST", make<og::PDST>()},
      {"PRM", make<og::PRM>()},             {"PRMstar", make<og::PRMstar>()},
      {"ProjEST", make<og::ProjEST>()},     {"pRRT", make<og::pRRT>()},
      {"pSBL", make<og::pSBL>()},           {"RLRT", make<og::RLRT>()},
      {"RRT", make<og::RRT>()},             {"RRTConnect", make<og::RRTConnect>()},
      {"RRTsharp", make<og::RRTsharp>()},   {"RRTstar", make<og::RRTstar>()},
      {"RRTXstatic", make<og::RRTXstatic>()}, {"SBL", make<og::SBL>()},
      {"SORRTstar", make<og::SORRTstar>()}, {"SPARS", make<og::SPARS>()},
      {"SPARStwo", make<og::SPARStwo>()},   {"SST", make<og::SST>()},
      {"STRIDE", make<og::STRIDE>()},       {"TRRT", make<og::TRRT>()},
      // mbm's own (batch_rrt_connect.h): RRTConnect laid out for checking states in batches.
      {"mbm::RRTConnect", make<BatchRRTConnect>()},
  };
  return table;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// MoveIt-level keys of a planner config that are not OMPL planner parameters.
bool isMoveItKey(const std::string& key) {
  return key == "type" || key == "longest_valid_segment_fraction" || key == "projection_evaluator" ||
         key == "enforce_joint_model_state_space" || key == "optimization_objective" ||
         key == "termination_condition" || key == "multi_query_planning_enabled" ||
         key == "interpolate" || key == "simplify_solutions" || key == "hybridize" || key == "experience";
}

}  // namespace

const std::vector<std::string>& PlannerRegistry::plannerTypes() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& [name, alloc] : allocators()) v.push_back(name);
    return v;
  }();
  return names;
}

std::string PlannerRegistry::canonicalType(const std::string& raw) {
  std::string name = raw;
  if (name.rfind("geometric::", 0) == 0) name = name.substr(11);
  const std::string l = lower(name);
  for (const auto& [type, alloc] : allocators()) {
    if (lower(type) == l) return type;
    // MoveIt drops the "1" of the KPIECE family.
    if (type.back() == '1' && lower(type.substr(0, type.size() - 1)) == l) return type;
  }
  return "";
}

PlannerRegistry PlannerRegistry::fromYaml(const std::filesystem::path& file) {
  PlannerRegistry reg;
  const Yaml doc = Yaml::loadFile(file);
  if (!doc.isMap()) doc.failExpected("a MoveIt ompl_planning.yaml (a map with planner_configs)");
  const Yaml configs = doc["planner_configs"];
  for (const std::string& name : configs.keys()) {
    const Yaml c = configs[name];
    if (!c.isMap()) {  // e.g. a group-level key written one level too deep
      warnOnce(file.string() + "#" + name, file.string() + ": planner_configs." + name + ": not a planner config, ignored");
      continue;
    }
    const std::string type = c.required("type", "an OMPL planner type such as geometric::RRTConnect").asString();
    PlannerConfig pc;
    pc.name = name;
    pc.type = canonicalType(type);
    pc.source = file.string();
    // Configs of planners OMPL 1.5 lacks (the original's files name TrajOpt, for one) are kept
    // and rejected only when used.
    if (pc.type.empty()) pc.type = type;
    for (const std::string& key : c.keys()) {
      if (key == "type") continue;
      if (!c[key].isScalar()) c[key].failExpected("a scalar parameter value");
      pc.params[key] = c[key].asString();
    }
    reg.configs_[name] = std::move(pc);
  }
  for (const std::string& key : doc.keys()) {
    if (key == "planner_configs") continue;
    const Yaml g = doc[key];
    if (!g.isMap()) continue;
    GroupPlanningSettings s;
    if (g["planner_configs"].defined()) s.planner_configs = g["planner_configs"].asStrings();
    s.longest_valid_segment_fraction = g["longest_valid_segment_fraction"].asDouble(0.0);
    s.default_planner_config = g["default_planner_config"].asString("");
    for (const auto& n : s.planner_configs)
      if (!reg.configs_.count(n))
        g["planner_configs"].fail("names planner config '" + n + "', which planner_configs does not define");
    reg.groups_[key] = std::move(s);
  }
  return reg;
}

GroupPlanningSettings PlannerRegistry::group(const std::string& name) const {
  auto it = groups_.find(name);
  return it == groups_.end() ? GroupPlanningSettings{} : it->second;
}

namespace {

// Where a spec's parameters start: its first single colon ("geometric::X" contains "::"), npos
// when it has none.
std::size_t paramSplit(const std::string& spec) {
  for (std::size_t i = 0; i < spec.size(); ++i)
    if (spec[i] == ':' && (i + 1 >= spec.size() || spec[i + 1] != ':') && (i == 0 || spec[i - 1] != ':')) return i;
  return std::string::npos;
}

}  // namespace

PlannerConfig PlannerRegistry::resolve(const std::string& spec) const {
  PlannerConfig pc = resolveName(spec);
  if (canonicalType(pc.type).empty())
    throw InputError(pc.source, "planner_configs." + pc.name + ".type",
                     "planner type '" + pc.type + "' is not one of OMPL 1.5's geometric planners or mbm's (known: " +
                         joinNames(plannerTypes()) + ")");
  experienceOf(pc);  // InputError for a bad value
  return pc;
}

std::string experienceOf(const PlannerConfig& config) {
  const auto it = config.params.find("experience");
  if (it == config.params.end() || it->second.empty()) return "";
  const std::string v = lower(it->second);
  const bool from_file = config.source != "command line" && !config.source.empty();
  if (v != "thunder" && v != "lightning")
    throw InputError(from_file ? config.source : "planner '" + config.name + "'",
                     from_file ? "planner_configs." + config.name + ".experience" : "experience",
                     "expected thunder or lightning (OMPL's experience planners), got '" + it->second + "'");
  if (PlannerRegistry::canonicalType(config.type).rfind("mbm::", 0) == 0)
    throw InputError(from_file ? config.source : "planner '" + config.name + "'", "experience",
                     "OMPL's experience planners wrap OMPL's planners, not " + config.type);
  return v;
}

std::vector<std::string> PlannerRegistry::splitSpecs(const std::string& list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = list.find(',', start);
    std::string piece = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    piece.erase(0, piece.find_first_not_of(" \t"));
    piece.erase(piece.find_last_not_of(" \t") + 1);
    if (!piece.empty()) {
      if (!out.empty() && piece.find('=') != std::string::npos && piece.find('=') < piece.find(':') &&
          out.back().find(':') != std::string::npos)
        out.back() += "," + piece;
      else
        out.push_back(piece);
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::vector<PlannerConfig> PlannerRegistry::resolveSweep(const std::string& spec) const {
  const PlannerConfig base = resolve(spec);
  // Per swept parameter, its values as text.
  std::vector<std::pair<std::string, std::vector<std::string>>> swept;
  std::size_t points = 1;
  auto number = [](const std::string& text, double& out) {  // the whole text, a finite number
    std::size_t used = 0;
    try {
      out = std::stod(text, &used);
    } catch (const std::exception&) {
      return false;
    }
    return used == text.size() && std::isfinite(out);
  };
  for (const auto& [key, value] : base.params) {
    const auto dots = value.find("..");
    if (dots == std::string::npos) continue;
    const auto colon = value.find(':', dots + 2);
    double lo = 0, hi = 0, step = 0;
    if (colon == std::string::npos || !number(value.substr(0, dots), lo) ||
        !number(value.substr(dots + 2, colon - dots - 2), hi) || !number(value.substr(colon + 1), step) || lo > hi ||
        !(step > 0))
      throw InputError("planner '" + spec + "'", key,
                       "expected a value or a sweep LO..HI:STEP with LO <= HI and STEP > 0, got '" + value + "'");
    const double span = (hi - lo) / step;
    if (span > kMaxSweepPoints)
      throw InputError("planner '" + spec + "'", key,
                       "a sweep of at most " + std::to_string(kMaxSweepPoints) + " configs, got '" + value + "'");
    std::vector<std::string> values;
    // Points as LO + i * STEP, up to HI give or take rounding, written with 12 digits (0.3, not
    // 0.30000000000000004).
    for (long i = 0; i <= static_cast<long>(std::floor(span + 1e-9)); ++i) {
      char text[32];
      std::snprintf(text, sizeof text, "%.12g", lo + static_cast<double>(i) * step);
      values.emplace_back(text);
    }
    points *= values.size();
    if (points > kMaxSweepPoints)
      throw InputError("planner '" + spec + "'", "",
                       "a sweep of at most " + std::to_string(kMaxSweepPoints) + " configs, got " + std::to_string(points));
    swept.emplace_back(key, std::move(values));
  }
  if (swept.empty()) return {base};
  const std::string who = spec.substr(0, paramSplit(spec));
  std::vector<PlannerConfig> out;
  std::vector<std::size_t> at(swept.size(), 0);  // the grid point, as an odometer
  for (std::size_t n = 0; n < points; ++n) {
    PlannerConfig pc = base;
    for (std::size_t k = 0; k < swept.size(); ++k) pc.params[swept[k].first] = swept[k].second[at[k]];
    std::string name = who + "[";
    bool first = true;
    for (const auto& [key, value] : pc.params) {
      name += (first ? "" : ",") + key + "=" + value;
      first = false;
    }
    pc.name = name + "]";
    out.push_back(std::move(pc));
    for (std::size_t k = swept.size(); k-- > 0;) {  // the last parameter turns fastest
      if (++at[k] < swept[k].second.size()) break;
      at[k] = 0;
    }
  }
  return out;
}

PlannerConfig PlannerRegistry::resolveName(const std::string& spec) const {
  const std::size_t split = paramSplit(spec);
  const std::string name = spec.substr(0, split);
  PlannerConfig pc;
  if (auto it = configs_.find(name); it != configs_.end()) {
    pc = it->second;
  } else {
    pc.type = canonicalType(name);
    pc.name = pc.type;
    pc.source = "command line";
    if (pc.type.empty()) {
      std::vector<std::string> known = plannerTypes();
      for (const auto& [n, c] : configs_) known.push_back(n);
      throw InputError("planner '" + name + "'", "", "unknown planner (known: " + joinNames(known) + ")");
    }
  }
  if (split != std::string::npos) {
    pc.name = spec;
    const std::string rest = spec.substr(split + 1);
    std::size_t start = 0;
    while (start <= rest.size()) {
      const std::size_t comma = rest.find(',', start);
      const std::string item = rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      if (!item.empty()) {
        const auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0)
          throw InputError("planner '" + spec + "'", "", "expected param=value, got '" + item + "'");
        pc.params[item.substr(0, eq)] = item.substr(eq + 1);
      }
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    pc.source = "command line";
  }
  return pc;
}

namespace {

bool parseNumber(const std::string& text, double& v) {
  if (text.empty()) return false;
  errno = 0;
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE;
}

// Sets one parameter, refusing what OMPL would choke on or take silently: a number parameter
// set to anything but a finite number, a negative value where OMPL's range suggestion starts
// at 0 (a range, a bias), a fraction above 1.
void setPlannerParam(ob::Planner& planner, const std::string& where, const std::string& key, std::string value) {
  const ob::GenericParamPtr param = planner.params().getParams().at(key);
  double current = 0;
  if (parseNumber(param->getValue(), current)) {
    if (value == "true") value = "1";
    if (value == "false") value = "0";
    double v = 0;
    if (!parseNumber(value, v) || !std::isfinite(v))
      throw InputError(where, key, "expected a finite number, got '" + value + "'");
    double lo = 0, step = 0, hi = 0;
    const std::string range = param->getRangeSuggestion();
    if (std::sscanf(range.c_str(), "%lf:%lf:%lf", &lo, &step, &hi) == 3 && lo == 0) {
      if (v < 0) throw InputError(where, key, "expected a number >= 0, got '" + value + "'");
      if (hi == 1 && step < 1 && v > 1) throw InputError(where, key, "expected a number in [0, 1], got '" + value + "'");
    }
  }
  bool ok = false;
  try {
    ok = param->setValue(value);
  } catch (const std::exception&) {
    ok = false;
  }
  if (!ok) throw InputError(where, key, "cannot set to '" + value + "' (OMPL refused it)");
}

}  // namespace

std::shared_ptr<ob::Planner> allocatePlanner(const PlannerConfig& config, const ob::SpaceInformationPtr& si) {
  const std::string type = PlannerRegistry::canonicalType(config.type);
  auto it = allocators().find(type);
  if (it == allocators().end())
    throw InputError("planner '" + config.name + "'", "", "unknown planner type '" + config.type +
                                                               "' (known: " + joinNames(PlannerRegistry::plannerTypes()) + ")");
  ob::PlannerPtr planner = it->second(si);
  const bool from_file = config.source != "command line" && !config.source.empty();
  for (const auto& [key, value] : config.params) {
    if (isMoveItKey(key)) continue;
    if (planner->params().hasParam(key)) {
      setPlannerParam(*planner, from_file ? config.source + ": planner_configs." + config.name : "planner '" + config.name + "'",
                      key, value);
      continue;
    }
    std::vector<std::string> known;
    planner->params().getParamNames(known);
    const std::string msg = "unknown parameter '" + key + "' for " + type + " (known: " + joinNames(known) + ")";
    if (from_file)
      warnOnce(config.source + "#" + config.name + "#" + key, config.source + ": planner_configs." + config.name + ": " + msg + "; ignored");
    else
      throw InputError("planner '" + config.name + "'", "", msg);
  }
  return planner;
}

}  // namespace mbm
