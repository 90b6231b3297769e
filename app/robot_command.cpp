// mbm robot fit-primitives: a mesh robot as a robot of primitive collision shapes.
// mbm robot fit-spheres: the spheres enclosing each link (the collision checker's first test).
#include "commands.h"

#include <mbm/collision.h>
#include <mbm/fit_sweep.h>
#include <mbm/error.h>
#include <mbm/kinematics.h>
#include <mbm/paths.h>
#include <mbm/robot_fit.h>
#include <mbm/sphere_model.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>

namespace mbm::app {

namespace {

struct FitCli {
  std::string robot, srdf, out, name;
  double grow = 0.001;
  int max_pieces = 4;
  double split_gain = 0.85;
  double joint_weight = RobotFitOptions{}.joint_weight;
  double joint_reach = RobotFitOptions{}.joint_reach;
  std::string shapes = "capsule,cylinder,box,sphere";
  bool no_visuals = false;
  bool json = false;
};

struct SpheresCli {
  std::string robot, srdf, out;
  int max_spheres = SphereFitOptions{}.max_spheres;
  double min_gain = SphereFitOptions{}.min_gain;
};

// A robot named on the command line: a built-in name, a description YAML, or a URDF (with
// --srdf, or an SRDF of the same name beside it).
RobotModelPtr loadCliRobot(const std::string& robot, const std::string& srdf, const ResourceResolver& resolver,
                           bool visual_meshes) {
  if (srdf.empty()) return loadRobot(robot, resolver, visual_meshes);
  RobotDescription d;
  d.urdf = resolver.resolve(robot);
  d.srdf = resolver.resolve(srdf);
  return RobotModel::load(d, resolver, visual_meshes);
}

// Prints the per-link table of a sphere model and its totals.
void printSphereTable(const SphereModel& spheres) {
  int w = 9;  // "all links"
  for (const std::string& n : spheres.link_names) w = std::max(w, static_cast<int>(n.size()));
  std::printf("%-*s %7s %14s %14s %7s\n", w, "link", "spheres", "geometry cm^3", "spheres cm^3", "ratio");
  double geometry = 0, volume = 0, ratios = 0;
  int fitted = 0;
  for (std::size_t i = 0; i < spheres.links.size(); ++i) {
    const LinkSpheres& l = spheres.links[i];
    if (l.spheres.empty()) continue;
    std::printf("%-*s %7zu %14.1f %14.1f %7.2f\n", w, spheres.link_names[i].c_str(), l.spheres.size(),
                1e6 * l.geometry_volume, 1e6 * l.sphere_volume, l.volumeRatio());
    geometry += l.geometry_volume;
    volume += l.sphere_volume;
    if (l.geometry_volume > 0) {
      ratios += l.volumeRatio();
      ++fitted;
    }
  }
  std::printf("%-*s %7zu %14.1f %14.1f %7.2f\n", w, "all links", spheres.sphereCount(), 1e6 * geometry, 1e6 * volume,
              geometry > 0 ? volume / geometry : 0.0);
  if (fitted > 0) std::printf("mean volume ratio over %d links: %.2f\n", fitted, ratios / fitted);
}

std::string shapesOf(const LinkFit& l) {
  if (l.kept) return "kept (primitives)";
  std::string s;
  for (const Primitive& p : l.primitives) s += (s.empty() ? "" : "+") + primitiveName(p);
  return s;
}

}  // namespace

CommandRun addRobotCommand(CLI::App& app, const GlobalOptions& global) {
  CLI::App* robot = app.add_subcommand("robot", "Robot model tools");
  robot->require_subcommand(1);
  auto o = std::make_shared<FitCli>();
  CLI::App* fit = robot->add_subcommand(
      "fit-primitives",
      "Turn a mesh robot into a robot of primitive collision shapes.\n"
      "  mbm robot fit-primitives ROBOT.urdf [--srdf ROBOT.srdf] --out DIR [--name NAME]\n"
      "Each link's collision meshes are enclosed by up to --max-pieces capsules, cylinders, boxes or spheres of\n"
      "small volume, tight near the joint axes (there volume costs --joint-weight more), grown by --grow;\n"
      "kinematics, groups and disabled pairs are kept; pairs the primitives make touch over the one or two joints\n"
      "between them where the meshes never do are disabled too. Writes DIR/NAME.urdf, NAME.srdf, joint_limits.yaml,\n"
      "kinematics.yaml and NAME.yaml (a robot description for --robot), and\n"
      "reports per link the shapes, the margin (how far they stand off the mesh at worst) and the volume\n"
      "ratio to the mesh's convex hull.");
  fit->add_option("robot", o->robot, "URDF, robot description YAML, or built-in robot name")->required();
  fit->add_option("--srdf", o->srdf, "SRDF for a URDF (default: one of the same name beside it, if any)");
  fit->add_option("--out", o->out, "Output folder")->required();
  fit->add_option("--name", o->name, "File names and robot description name (default: the robot's name)");
  fit->add_option("--grow", o->grow, "Growth of every primitive after fitting (m)")->capture_default_str();
  fit->add_option("--split-gain", o->split_gain,
                  "A cut is kept when its pieces' volume is below this fraction of one primitive's")
      ->capture_default_str();
  fit->add_option("--joint-weight", o->joint_weight,
                  "Extra cost of primitive volume near the link's joint axes (0: fits compared by volume alone)")
      ->capture_default_str();
  fit->add_option("--joint-reach", o->joint_reach,
                  "How far from a joint axis the extra cost reaches, as a fraction of the link's size")
      ->capture_default_str();
  fit->add_option("--shapes", o->shapes, "Primitive types to fit (rounded ones sweep closer to round links)")
      ->capture_default_str();
  fit->add_flag("--no-visuals", o->no_visuals, "Write no visual geometry (default: the primitives in the link colours)");
  fit->add_option("--max-pieces", o->max_pieces, "Primitives per link at most (cut where that is clearly smaller)")
      ->capture_default_str();
  fit->add_flag("--json", o->json, "Print the per-link report as JSON");

  auto so = std::make_shared<SpheresCli>();
  CLI::App* spheres = robot->add_subcommand(
      "fit-spheres",
      "Fit the spheres that enclose each link's collision geometry.\n"
      "  mbm robot fit-spheres ROBOT.yaml|ROBOT.urdf [--srdf ROBOT.srdf] [--out FILE] [--max-spheres N] [--min-gain G]\n"
      "The collision checker tests them first: a state where no sphere touches anything is free without\n"
      "the exact test. Every point of each link's collision geometry (primitives, meshes' convex hulls) lies\n"
      "in one of its spheres. Writes NAME.spheres.yaml beside the robot description (--out: elsewhere), which\n"
      "mbm reads while it matches the robot's geometry (else it fits and caches its own), and prints per link\n"
      "the spheres, the geometry's and the spheres' volumes and their ratio.");
  spheres->add_option("robot", so->robot, "Robot description YAML, URDF, or built-in robot name")->required();
  spheres->add_option("--srdf", so->srdf, "SRDF for a URDF (default: one of the same name beside it, if any)");
  spheres->add_option("--out", so->out, "Output file (default: NAME.spheres.yaml beside the description)");
  spheres->add_option("--max-spheres", so->max_spheres, "Spheres per link at most")->capture_default_str();
  spheres->add_option("--min-gain", so->min_gain,
                      "Add a sphere only while each one added saves this share of the spheres' volume")
      ->capture_default_str();

  return [o, so, spheres, &global]() {
    if (spheres->parsed()) {
      if (so->max_spheres < 1) throw InputError("--max-spheres", "", "expected at least 1, got " + std::to_string(so->max_spheres));
      if (!(so->min_gain >= 0.0 && so->min_gain < 1.0))
        throw InputError("--min-gain", "", "expected a share in [0, 1), got " + std::to_string(so->min_gain));
      const ResourceResolver resolver = makeResolver(global);
      const RobotModelPtr model = loadCliRobot(so->robot, so->srdf, resolver, false);
      const std::filesystem::path out = so->out.empty() ? sphereModelPathBeside(*model) : std::filesystem::path(so->out);
      if (out.empty()) throw InputError("--out", "", "expected an output file (the robot has no description file to write beside)");
      SphereFitOptions options;
      options.max_spheres = so->max_spheres;
      options.min_gain = so->min_gain;
      const auto start = std::chrono::steady_clock::now();
      const SphereModel fitted = fitSphereModel(*model, options);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      writeSphereModel(fitted, out);
      printSphereTable(fitted);
      std::printf("fitted in %.2f s; sphere model: %s\n", seconds, out.c_str());
      return 0;
    }
    if (o->grow < 0) throw InputError("--grow", "", "expected a distance >= 0");
    const ResourceResolver resolver = makeResolver(global);
    const RobotModelPtr model = loadCliRobot(o->robot, o->srdf, resolver, true);
    RobotFitOptions options;
    options.grow = o->grow;
    options.primitive_visuals = !o->no_visuals;
    if (o->max_pieces < 1) throw InputError("--max-pieces", "", "expected at least 1");
    options.max_pieces = o->max_pieces;
    if (!(o->split_gain > 0 && o->split_gain <= 1)) throw InputError("--split-gain", "", "expected a fraction in (0, 1]");
    options.fit.split_gain = o->split_gain;
    if (!(o->joint_weight >= 0)) throw InputError("--joint-weight", "", "expected a number >= 0");
    if (!(o->joint_reach > 0)) throw InputError("--joint-reach", "", "expected a fraction > 0");
    options.joint_weight = o->joint_weight;
    options.joint_reach = o->joint_reach;
    const std::string& t = o->shapes;
    options.fit.allow_capsule = t.find("capsule") != std::string::npos;
    options.fit.allow_cylinder = t.find("cylinder") != std::string::npos;
    options.fit.allow_box = t.find("box") != std::string::npos;
    options.fit.allow_sphere = t.find("sphere") != std::string::npos;
    if (!options.fit.allow_capsule && !options.fit.allow_cylinder && !options.fit.allow_box && !options.fit.allow_sphere)
      throw InputError("--shapes", "", "expected some of capsule, cylinder, box, sphere; got '" + t + "'");
    const auto start = std::chrono::steady_clock::now();
    RobotFit fit = fitRobotPrimitives(*model, options, [&](const std::string& link, std::size_t done, std::size_t total) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::fprintf(stderr, "mbm: fitting %s (%zu of %zu links with meshes, %.0f s so far)\n", link.c_str(), done + 1, total, s);
    });
    // The robot as fitted so far, with the pairs disabled so far.
    const auto fittedModel = [&]() {
      return RobotModel::fromStrings(fittedUrdf(*model, fit, options, ""), modelSrdf(*model, "", fit.disabled), resolver,
                                     "fitted.urdf");
    };
    // Links whose primitives touch at the default state (their meshes do not): refit links
    // that are not parent and child with more pieces (every cut that pays kept), three times
    // at most (8, 12, 16 pieces: the Fetch's torso needs 16 to clear its tucked arm); disable
    // parent-child pairs that still touch, as MoveIt's setup assistant disables adjacent links.
    const auto touching = [&]() {
      const RobotModelPtr fitted = fittedModel();
      KinematicState state(fitted);
      state.setPositions(VecX::Map(model->defaultPositions().data(), static_cast<Eigen::Index>(model->defaultPositions().size())));
      forwardKinematics(*fitted, state);
      CollisionOptions self;
      self.check_world = false;
      CollisionContext ctx(CollisionWorld::create(fitted, PlanningScene{}, self));
      std::vector<Contact> contacts;
      ctx.contacts(state, contacts);
      std::vector<std::pair<int, int>> pairs;
      for (const Contact& c : contacts) {
        const int a = model->linkIndex(c.body_a), b = model->linkIndex(c.body_b);
        if (a >= 0 && b >= 0) pairs.emplace_back(a, b);
      }
      return pairs;
    };
    const auto adjacent = [&](int a, int b) { return model->link(a).parent_link == b || model->link(b).parent_link == a; };
    for (int round = 1; round <= 3; ++round) {
      std::set<int> refit;
      for (const auto& [a, b] : touching())
        if (!adjacent(a, b)) refit.insert({a, b});
      if (refit.empty()) break;
      RobotFitOptions more = options;
      more.max_pieces = options.max_pieces + 4 * round;
      more.fit.split_gain = 1.0;  // any cut whose pieces cost less
      for (int l : refit) {
        std::fprintf(stderr, "mbm: note: %s touches a link that is not its parent or child at the default state: refit with %d pieces\n",
                     model->link(l).name.c_str(), more.max_pieces);
        fit.links[static_cast<std::size_t>(l)] = fitLinkPrimitives(*model, l, more);
      }
    }
    for (const auto& [a, b] : touching()) {
      const std::string& na = model->link(a).name;
      const std::string& nb = model->link(b).name;
      if (adjacent(a, b)) {
        fit.disabled.push_back({na, nb, "Adjacent"});
        std::fprintf(stderr, "mbm: note: %s and %s (parent and child) touch at the default state: disabled\n", na.c_str(),
                     nb.c_str());
      } else {
        std::fprintf(stderr, "mbm: warning: %s and %s touch at the default state (not adjacent: kept)\n", na.c_str(),
                     nb.c_str());
      }
    }
    // Pairs the primitives make touch somewhere over the one or two joints between them where
    // the meshes never do (a fingertip's cylinder rim dipping into its middle phalanx): disabled,
    // as the real robot never reports them.
    for (const SweptPair& p : pairsOnlyTheFitTouches(model, fittedModel())) {
      fit.disabled.push_back({p.link_a, p.link_b, p.adjacent ? "Adjacent" : "Never"});
      std::fprintf(stderr, "mbm: note: %s and %s touch over the %d joint(s) between them, their meshes never: disabled\n",
                   p.link_a.c_str(), p.link_b.c_str(), p.joints);
    }
    const std::string name = o->name.empty() ? model->name() : o->name;
    const auto yaml = writeFittedRobot(*model, fit, options, o->out, name,
                                       "written by mbm robot fit-primitives from " + std::filesystem::path(o->robot).filename().string());
    double volume = 0, hull = 0;
    if (o->json) {
      nlohmann::json j;
      j["description"] = yaml.string();
      for (const LinkFit& l : fit.links) {
        if (l.primitives.empty() && !l.kept) continue;
        j["links"].push_back({{"link", l.link}, {"shapes", shapesOf(l)}, {"vertices", l.vertices},
                              {"margin", l.margin}, {"volume", l.volume}, {"hull_volume", l.hull_volume},
                              {"volume_ratio", l.volumeRatio()}});
      }
      std::printf("%s\n", j.dump(2).c_str());
      return 0;
    }
    std::printf("%-32s %-24s %9s %11s %12s\n", "link", "shapes", "vertices", "margin mm", "volume/hull");
    for (const LinkFit& l : fit.links) {
      if (l.primitives.empty() && !l.kept) continue;
      if (l.kept) {
        std::printf("%-32s %-24s\n", l.link.c_str(), shapesOf(l).c_str());
        continue;
      }
      volume += l.volume;
      hull += l.hull_volume;
      std::printf("%-32s %-24s %9zu %11.1f %12.2f\n", l.link.c_str(), shapesOf(l).c_str(), l.vertices, 1000 * l.margin,
                  l.volumeRatio());
    }
    if (hull > 0) std::printf("all fitted links: volume / hull volume %.2f\n", volume / hull);
    std::printf("robot description: %s\n", yaml.c_str());
    return 0;
  };
}

}  // namespace mbm::app
