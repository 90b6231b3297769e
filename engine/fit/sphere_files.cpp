// Sphere model files (sphere_model.h): the geometry fingerprint, YAML writing and strict
// reading, the file beside the robot, the user cache and the per-process memo.
#include <mbm/error.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/sphere_model.h>
#include <mbm/yaml.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <mutex>

namespace mbm {

namespace fs = std::filesystem;

namespace {

// ---- fingerprint: FNV-1a over a fixed byte encoding ---------------------------------------

class Fnv {
 public:
  void byte(unsigned char b) {
    h_ ^= b;
    h_ *= 0x100000001b3ull;
  }
  void u64(std::uint64_t v) {
    for (int k = 0; k < 8; ++k) byte(static_cast<unsigned char>(v >> (8 * k)));  // little-endian everywhere
  }
  void str(const std::string& s) {
    u64(s.size());
    for (char c : s) byte(static_cast<unsigned char>(c));
  }
  // Numbers in nanometres (or 1e-9 of a unit): the same on every machine although the
  // rotations come from each machine's sin and cos, whose last bits may differ.
  void num(double v) {
    const double q = std::round(v * 1e9);
    u64(static_cast<std::uint64_t>(static_cast<std::int64_t>(std::isfinite(q) ? q : 0.0)));
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

std::string hex16(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// Shortest text that reads back as exactly v (without an exponent for robot sizes).
std::string exact(double v) {
  if (v == 0.0) return "0";
  char buf[400];
  const bool plain = std::abs(v) >= 1e-9 && std::abs(v) < 1e9;
  const auto r = plain ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed)
                       : std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A name as a YAML scalar: plain when that reads back as the same string, else quoted.
std::string yamlString(const std::string& s) {
  bool plain = !s.empty();
  for (char c : s) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '/');
  plain = plain && !std::isdigit(static_cast<unsigned char>(s[0])) && s[0] != '-' && s[0] != '.' && s != "null" &&
          s != "Null" && s != "NULL";
  if (plain) return s;
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

std::string envOr(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : std::string();
}

fs::path cacheDir() {
  if (std::string d = envOr("MBM_CACHE_DIR"); !d.empty()) return d;
  if (std::string d = envOr("XDG_CACHE_HOME"); !d.empty()) return fs::path(d) / "mbm";
  if (std::string d = envOr("HOME"); !d.empty()) return fs::path(d) / ".cache" / "mbm";
  return {};
}

std::string fileSafe(const std::string& s) {
  std::string o;
  for (char c : s) o += (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.') ? c : '_';
  return o.empty() ? "robot" : o;
}

// A link the fit gives spheres: some collision geometry that is not an empty mesh.
bool hasGeometry(const LinkModel& l) {
  for (const LinkGeometry& g : l.collision)
    if (g.shape.type != Shape::Type::Mesh || (g.shape.mesh && !g.shape.mesh->vertices.empty())) return true;
  return false;
}

}  // namespace

std::uint64_t collisionFingerprint(const RobotModel& model) {
  Fnv h;
  h.str("mbm collision geometry 1");
  h.u64(model.links().size());
  for (const LinkModel& l : model.links()) {
    h.str(l.name);
    h.u64(l.collision.size());
    for (const LinkGeometry& g : l.collision) {
      h.u64(static_cast<std::uint64_t>(g.shape.type));
      h.u64(g.shape.dimensions.size());
      for (double d : g.shape.dimensions) h.num(d);
      for (int r = 0; r < 3; ++r) {
        h.num(g.origin.translation()[r]);
        for (int c = 0; c < 3; ++c) h.num(g.origin.linear()(r, c));
      }
      if (g.shape.type == Shape::Type::Mesh && g.shape.mesh) {
        h.u64(g.shape.mesh->vertices.size());
        for (const Vec3& v : g.shape.mesh->vertices)
          for (int k = 0; k < 3; ++k) h.num(v[k]);
      }
      if (g.shape.type == Shape::Type::Plane)
        for (double c : g.shape.plane) h.num(c);
    }
  }
  return h.value();
}

std::string sphereModelYaml(const SphereModel& spheres) {
  std::string o;
  o += "# Spheres enclosing the collision geometry of each link of robot '" + spheres.robot + "' (link frames,\n";
  o += "# metres): every point of a link's collision geometry lies in one of the link's spheres.\n";
  o += "# Written by mbm robot fit-spheres; valid while the geometry's fingerprint is this one.\n";
  o += "robot: " + yamlString(spheres.robot) + "\n";
  o += "fingerprint: \"" + hex16(spheres.fingerprint) + "\"\n";
  o += "sphere_count: " + std::to_string(spheres.sphereCount()) + "\n";
  o += "links:\n";
  for (std::size_t i = 0; i < spheres.links.size(); ++i) {
    const LinkSpheres& l = spheres.links[i];
    o += "  - link: " + yamlString(i < spheres.link_names.size() ? spheres.link_names[i] : std::string()) + "\n";
    if (l.spheres.empty()) {
      o += "    spheres: []\n";
      continue;
    }
    o += "    geometry_volume: " + exact(l.geometry_volume) + "\n";
    o += "    sphere_volume: " + exact(l.sphere_volume) + "\n";
    o += "    spheres:  # x y z radius\n";
    for (const CollisionSphere& s : l.spheres)
      o += "      - [" + exact(s.centre.x()) + ", " + exact(s.centre.y()) + ", " + exact(s.centre.z()) + ", " +
           exact(s.radius) + "]\n";
  }
  return o;
}

void writeSphereModel(const SphereModel& spheres, const fs::path& file) {
  writeFileAtomic(file, sphereModelYaml(spheres));
}

SphereModel readSphereModel(const fs::path& file, const RobotModel& model) {
  const Yaml doc = Yaml::loadFile(file);
  if (!doc.isMap()) doc.failExpected("a sphere model (a map with robot, fingerprint and links)");
  doc.warnUnknownKeys({"robot", "fingerprint", "sphere_count", "links"});
  SphereModel out;
  const Yaml robot = doc.required("robot", "the robot's name");
  out.robot = robot.asString();
  if (out.robot != model.name())
    robot.fail("expected '" + model.name() + "' (the robot loaded), got '" + out.robot + "'");
  const Yaml fp = doc.required("fingerprint", "16 hex digits");
  const std::string text = fp.asString();
  std::uint64_t value = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), value, 16);
  if (text.size() != 16 || r.ec != std::errc() || r.ptr != text.data() + text.size())
    fp.failExpected("16 hex digits");
  out.fingerprint = value;
  const std::uint64_t mine = collisionFingerprint(model);
  if (value != mine)
    fp.fail("expected " + hex16(mine) + " (the collision geometry of robot " + model.name() + " as loaded), got " +
            text + ": the spheres were made for other geometry (refit with mbm robot fit-spheres)");
  const Yaml links = doc.required("links", "a list with an entry per link");
  if (!links.isSequence()) links.failExpected("a list with an entry per link");
  if (links.size() != model.links().size())
    links.fail("expected " + std::to_string(model.links().size()) + " links (robot " + model.name() + "), got " +
               std::to_string(links.size()));
  std::size_t count = 0;
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Yaml e = links[i];
    if (!e.isMap()) e.failExpected("a map with link and spheres");
    e.warnUnknownKeys({"link", "geometry_volume", "sphere_volume", "spheres"});
    const LinkModel& lm = model.link(static_cast<int>(i));
    const Yaml name = e.required("link", "the link's name");
    if (name.asString() != lm.name) name.fail("expected '" + lm.name + "' (link " + std::to_string(i) + " of the robot), got '" + name.asString() + "'");
    out.link_names.push_back(lm.name);
    LinkSpheres ls;
    const auto volume = [&](const char* key) {
      const Yaml v = e[key];
      if (!v.defined()) return 0.0;
      const double x = v.asDouble();
      if (!(x >= 0) || !std::isfinite(x)) v.failExpected("a volume >= 0 (m^3)");
      return x;
    };
    ls.geometry_volume = volume("geometry_volume");
    ls.sphere_volume = volume("sphere_volume");
    const Yaml sp = e.required("spheres", "a list of [x, y, z, radius]");
    if (!sp.isSequence()) sp.failExpected("a list of [x, y, z, radius]");
    for (std::size_t k = 0; k < sp.size(); ++k) {
      const Yaml s = sp[k];
      const std::vector<double> v = s.asDoubles(4);
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]) || !std::isfinite(v[3]) || !(v[3] >= 0))
        s.failExpected("[x, y, z, radius] with finite numbers and radius >= 0");
      ls.spheres.push_back({Vec3(v[0], v[1], v[2]), v[3]});
    }
    if (hasGeometry(lm) != !ls.spheres.empty())
      sp.fail(hasGeometry(lm) ? "expected spheres: link " + lm.name + " has collision geometry, got none"
                              : "expected none: link " + lm.name + " has no collision geometry, got " + std::to_string(ls.spheres.size()));
    count += ls.spheres.size();
    out.links.push_back(std::move(ls));
  }
  if (const Yaml c = doc["sphere_count"]; c.defined() && c.asDouble() != static_cast<double>(count))
    c.fail("expected " + std::to_string(count) + " (the spheres listed), got " + c.asString());
  return out;
}

fs::path sphereModelPathBeside(const RobotModel& model) {
  const RobotDescription& d = model.description();
  const fs::path& base = !d.source.empty() ? d.source : d.urdf;
  if (base.empty()) return {};
  return base.parent_path() / (base.stem().string() + ".spheres.yaml");
}

fs::path sphereModelCachePath(const RobotModel& model) {
  const fs::path dir = cacheDir();
  if (dir.empty()) return {};
  return dir / "spheres" / (fileSafe(model.name()) + "-" + hex16(collisionFingerprint(model)) + ".yaml");
}

namespace {

// Beside file, else cache, else a fit written to the cache.
SphereModelPtr findOrFit(const RobotModel& model) {
  if (const fs::path beside = sphereModelPathBeside(model); !beside.empty() && fs::exists(beside)) {
    try {
      return std::make_shared<const SphereModel>(readSphereModel(beside, model));
    } catch (const InputError& e) {
      warnOnce("spheres beside " + beside.string(), std::string(e.what()) + " (using the cache or a new fit instead)");
    }
  }
  const fs::path cache = sphereModelCachePath(model);
  if (!cache.empty() && fs::exists(cache)) {
    try {
      return std::make_shared<const SphereModel>(readSphereModel(cache, model));
    } catch (const InputError& e) {
      warnOnce("spheres cached " + cache.string(), std::string(e.what()) + " (fitting again)");
    }
  }
  auto fitted = std::make_shared<const SphereModel>(fitSphereModel(model));
  if (cache.empty()) {
    warnOnce("sphere cache", "no cache folder for sphere models ($MBM_CACHE_DIR, $XDG_CACHE_HOME and $HOME are unset): "
                             "robot " + model.name() + "'s spheres are fitted again in every process");
    return fitted;
  }
  try {
    writeSphereModel(*fitted, cache);
  } catch (const std::exception& e) {
    warnOnce("sphere cache", std::string(e.what()) + ": sphere models are not cached (robot " + model.name() +
                                 "'s are fitted again in every process)");
  }
  return fitted;
}

struct MemoEntry {
  std::once_flag once;
  SphereModelPtr spheres;
};

}  // namespace

SphereModelPtr sphereModelFor(const RobotModelPtr& model) {
  MBM_ASSERT(model != nullptr);
  static std::mutex mutex;
  // By model object (no hashing of its meshes on every call), then by geometry and description
  // (a robot loaded twice shares its entry).
  static std::map<const RobotModel*, std::pair<std::weak_ptr<const RobotModel>, std::shared_ptr<MemoEntry>>> by_object;
  static std::map<std::pair<std::string, std::uint64_t>, std::shared_ptr<MemoEntry>> by_geometry;
  std::shared_ptr<MemoEntry> entry;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (const auto it = by_object.find(model.get()); it != by_object.end() && it->second.first.lock() == model)
      entry = it->second.second;
  }
  if (!entry) {
    const std::pair<std::string, std::uint64_t> key{model->name() + "\n" + sphereModelPathBeside(*model).string(),
                                                    collisionFingerprint(*model)};
    const std::lock_guard<std::mutex> lock(mutex);
    auto& e = by_geometry[key];
    if (!e) e = std::make_shared<MemoEntry>();
    entry = e;
    by_object[model.get()] = {model, entry};
  }
  std::call_once(entry->once, [&]() { entry->spheres = findOrFit(*model); });
  return entry->spheres;
}

}  // namespace mbm
