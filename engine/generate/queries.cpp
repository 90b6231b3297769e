#include <mbm/error.h>
#include <mbm/generator.h>
#include <mbm/yaml.h>

#include <algorithm>

namespace mbm {

namespace {

bool readFlag(const Yaml& node) {
  if (!node.defined()) return false;
  // The original writes attached: "False" / "True" (strings); accept YAML booleans too.
  const std::string s = node.asString();
  if (s == "True" || s == "true" || s == "TRUE" || s == "yes") return true;
  if (s == "False" || s == "false" || s == "FALSE" || s == "no") return false;
  node.failExpected("true or false");
}

Vec3 readTolerance(const Yaml& node, const Vec3& fallback) {
  if (!node.defined()) return fallback;
  const auto v = node.asDoubles(3);
  for (double x : v)
    if (!(x >= 0)) node.fail("expected tolerances >= 0, got " + std::to_string(x));
  return Vec3(v[0], v[1], v[2]);
}

void readList(const Yaml& doc, const char* key, std::vector<ObjectQuery>& out) {
  const Yaml list = doc[key];
  if (!list.defined()) return;
  if (!list.isSequence()) list.failExpected("a list of queries {objects, tag, offset, attached}");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Yaml q = list[i];
    if (!q.isMap()) q.failExpected("a query {objects, tag, offset, attached}");
    q.warnUnknownKeys({"objects", "tag", "offset", "attached"});
    ObjectQuery base;
    base.tag = q["tag"].asString("");
    base.attached = readFlag(q["attached"]);
    const Yaml off = q.required("offset", "{position, orientation, position_tol, orientation_tol}");
    if (!off.isMap()) off.failExpected("{position, orientation, position_tol, orientation_tol}");
    off.warnUnknownKeys({"position", "orientation", "position_tol", "orientation_tol"});
    if (off["position"].defined()) {
      const auto p = off["position"].asDoubles(3);
      base.offset.translation() = Vec3(p[0], p[1], p[2]);
    }
    if (off["orientation"].defined()) {
      const auto o = off["orientation"].asDoubles(4);
      base.offset.linear() = quatFromXYZW(o[0], o[1], o[2], o[3]).toRotationMatrix();
    }
    base.position_tolerance = readTolerance(off["position_tol"], base.position_tolerance);
    base.orientation_tolerance = readTolerance(off["orientation_tol"], base.orientation_tolerance);
    const Yaml objects = q.required("objects", "a list of object ids");
    const auto names = objects.asStrings();
    if (names.empty()) objects.fail("expected at least one object id");
    for (std::size_t k = 0; k < names.size(); ++k) {
      ObjectQuery oq = base;
      oq.object = names[k];
      oq.field = objects[k].field();
      out.push_back(std::move(oq));
    }
  }
}

}  // namespace

QuerySet loadQueries(const std::filesystem::path& file) {
  const Yaml doc = Yaml::loadFile(file);
  if (!doc.isMap()) doc.failExpected("a map with goal_queries (and start_queries)");
  doc.warnUnknownKeys({"start_queries", "goal_queries"});
  QuerySet s;
  readList(doc, "start_queries", s.start);
  readList(doc, "goal_queries", s.goal);
  if (s.goal.empty()) doc.required("goal_queries", "a list of goal queries").fail("expected at least one goal query");
  return s;
}

std::string queryName(const Query& q) {
  // Every end-effector on the same object query (a hand's fingertips): name it once.
  if (!q.empty() && std::all_of(q.begin(), q.end(), [&](const ObjectQuery& o) { return o.name() == q.front().name(); }))
    return q.front().name();
  std::string n;
  for (const ObjectQuery& o : q) n += (n.empty() ? "" : "+") + o.name();
  return n;
}

}  // namespace mbm
