#include <mbm/error.h>
#include <mbm/log.h>
#include <mbm/paths.h>
#include <mbm/robot_model.h>
#include <mbm/yaml.h>

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <mutex>
#include <sstream>

namespace fs = std::filesystem;

namespace mbm {

std::string to_string(JointModel::Type type) {
  switch (type) {
    case JointModel::Type::Fixed: return "fixed";
    case JointModel::Type::Revolute: return "revolute";
    case JointModel::Type::Continuous: return "continuous";
    case JointModel::Type::Prismatic: return "prismatic";
  }
  return "unknown";
}

namespace {

// urdfdom reports parse errors through console_bridge; collect them for our one-line error.
class CollectingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && messages.empty()) messages = text;
  }
  std::string messages;
};

std::mutex g_urdf_mutex;  // console_bridge's handler is global

urdf::ModelInterfaceSharedPtr parseUrdfText(const std::string& text, const std::string& name) {
  // urdfdom parses with the old TinyXML 2.6, which reads past the end of some malformed input
  // (a fuzz finding, tests/data/fuzz/urdf): only XML that tinyxml2 reads, with no NUL inside,
  // is handed to it.
  {
    tinyxml2::XMLDocument check;
    if (text.find('\0') != std::string::npos)
      throw InputError(name, "", "malformed URDF: a NUL byte in the text");
    if (check.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
      throw InputError(name, "", std::string("malformed URDF: ") + (check.ErrorStr() ? check.ErrorStr() : "not XML"));
    // urdfdom links a child to its parent before it checks the tree, and leaks the links when a
    // joint loop makes it give up (a fuzz finding): loops are refused here first.
    std::map<std::string, std::string> parent_of;  // child link -> parent link
    const tinyxml2::XMLElement* robot = check.FirstChildElement("robot");
    for (const tinyxml2::XMLElement* j = robot ? robot->FirstChildElement("joint") : nullptr; j;
         j = j->NextSiblingElement("joint")) {
      const tinyxml2::XMLElement* pe = j->FirstChildElement("parent");
      const tinyxml2::XMLElement* ce = j->FirstChildElement("child");
      const char* pl = pe ? pe->Attribute("link") : nullptr;
      const char* cl = ce ? ce->Attribute("link") : nullptr;
      if (!pl || !cl) continue;  // urdfdom names what is missing
      const std::string jn = j->Attribute("name") ? j->Attribute("name") : "";
      if (std::string(pl) == cl)
        throw InputError(name, "joint '" + jn + "'", "a joint whose parent and child are one link ('" + std::string(cl) + "')");
      if (!parent_of.emplace(cl, pl).second)
        throw InputError(name, "joint '" + jn + "'", "link '" + std::string(cl) + "' is the child of two joints (a URDF is a tree)");
    }
    for (const auto& entry : parent_of) {
      std::string l = entry.first;
      for (std::size_t steps = 0; parent_of.count(l); ++steps) {
        l = parent_of.at(l);
        if (steps > parent_of.size())
          throw InputError(name, "link '" + entry.first + "'", "the joints form a loop through this link (a URDF is a tree)");
      }
    }
  }
  std::lock_guard<std::mutex> lock(g_urdf_mutex);
  CollectingHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    std::string msg = handler.messages.empty() ? "not a valid URDF" : handler.messages;
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    throw InputError(name, "", "malformed URDF: " + msg);
  }
  return model;
}

Pose toPose(const urdf::Pose& p) {
  double x, y, z, w;
  p.rotation.getQuaternion(x, y, z, w);
  return makePose(Vec3(p.position.x, p.position.y, p.position.z), quatFromXYZW(x, y, z, w));
}

std::string collisionField(const std::string& link, const char* kind, std::size_t i) {
  return "link '" + link + "' " + kind + "[" + std::to_string(i) + "]";
}

}  // namespace

// Builds a RobotModel; a friend so that RobotModel stays immutable from the outside.
class RobotModelBuilder {
 public:
  RobotModelBuilder(const ResourceResolver& resolver, std::string urdf_name, bool visual_meshes = true)
      : resolver_(resolver), urdf_name_(std::move(urdf_name)), visual_meshes_(visual_meshes) {}

  std::shared_ptr<RobotModel> build(const std::string& urdf_text, const std::string& srdf_text,
                                    const std::string& srdf_name) {
    model_.reset(new RobotModel());
    const urdf::ModelInterfaceSharedPtr urdf = parseUrdfText(urdf_text, urdf_name_);
    // urdfdom's links own their children and parent joints through shared pointers: a URDF
    // whose links form a loop makes a cycle of them that outlives the model. Cut them when done.
    struct Unlink {
      urdf::ModelInterface& m;
      ~Unlink() {
        for (auto& [name, link] : m.links_) {
          if (!link) continue;
          link->child_links.clear();
          link->child_joints.clear();
          link->parent_joint.reset();
        }
      }
    } unlink{*urdf};
    buildTree(*urdf);
    if (!srdf_text.empty()) parseSrdf(srdf_text, srdf_name);
    computeDefaults();
    return model_;
  }

  void applyLimits(const fs::path& file);
  void applyDefaultState(const RobotDescription& d);
  void readKinematics(const fs::path& file);
  RobotModel& model() { return *model_; }

 private:
  void buildTree(const urdf::ModelInterface& urdf);
  std::optional<LinkGeometry> convertGeometry(const urdf::Geometry& g, const urdf::Pose& origin,
                                              const std::string& field, bool collision);
  void parseSrdf(const std::string& text, const std::string& name);
  void computeDefaults();

  const ResourceResolver& resolver_;
  std::string urdf_name_;
  bool visual_meshes_ = true;
  std::shared_ptr<RobotModel> model_;
};

std::optional<LinkGeometry> RobotModelBuilder::convertGeometry(const urdf::Geometry& g,
                                                               const urdf::Pose& origin,
                                                               const std::string& field,
                                                               bool collision) {
  LinkGeometry out;
  out.origin = toPose(origin);
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      out.shape.type = Shape::Type::Box;
      out.shape.dimensions = {b.dim.x, b.dim.y, b.dim.z};
      break;
    }
    case urdf::Geometry::SPHERE: {
      out.shape.type = Shape::Type::Sphere;
      out.shape.dimensions = {static_cast<const urdf::Sphere&>(g).radius};
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      out.shape.type = Shape::Type::Cylinder;
      out.shape.dimensions = {c.length, c.radius};
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      out.shape.type = Shape::Type::Mesh;
      out.shape.mesh_resource = m.filename;
      out.shape.mesh_scale = Vec3(m.scale.x, m.scale.y, m.scale.z);
      std::vector<fs::path> tried;
      const fs::path file = resolver_.tryResolve(m.filename, urdf_name_, &tried);
      if (file.empty()) {
        std::string where;
        for (std::size_t i = 0; i < tried.size(); ++i) where += (i ? ", " : "") + tried[i].string();
        if (tried.empty()) where = "no package folders (set MBM_PACKAGE_PATH or --packages)";
        const std::string msg = "mesh '" + m.filename + "' not found; tried: " + where;
        if (collision) throw InputError(urdf_name_, field, msg);
        warn(urdf_name_ + ": " + field + ": visual " + msg + "; the visual is left out");
        return std::nullopt;
      }
      out.shape.mesh_file = file;
      if (!collision && !visual_meshes_) break;  // located; read only when drawn
      try {
        out.shape.mesh = loadMeshFile(file, out.shape.mesh_scale);
      } catch (const InputError& e) {
        if (collision) throw InputError(urdf_name_, field, e.what());
        warn(urdf_name_ + ": " + field + ": " + e.what() + "; the visual is left out");
        return std::nullopt;
      }
      break;
    }
  }
  for (double d : out.shape.dimensions)
    if (!(d > 0.0) && collision)
      throw InputError(urdf_name_, field, "geometry dimensions must be positive");
  return out;
}

void RobotModelBuilder::buildTree(const urdf::ModelInterface& urdf) {
  RobotModel& m = *model_;
  m.name_ = urdf.getName();
  const urdf::LinkConstSharedPtr root = urdf.getRoot();
  if (!root) throw InputError(urdf_name_, "", "URDF has no root link");

  // Depth-first, children in urdfdom's order, so that parents come before children.
  std::function<void(const urdf::LinkConstSharedPtr&, int)> visit =
      [&](const urdf::LinkConstSharedPtr& link, int parent_joint) {
        const int index = static_cast<int>(m.links_.size());
        LinkModel lm;
        lm.name = link->name;
        lm.parent_joint = parent_joint;
        lm.parent_link = parent_joint >= 0 ? m.joints_[static_cast<std::size_t>(parent_joint)].parent_link : -1;
        for (std::size_t i = 0; i < link->collision_array.size(); ++i) {
          const auto& c = link->collision_array[i];
          if (!c || !c->geometry) continue;
          auto g = convertGeometry(*c->geometry, c->origin, collisionField(link->name, "collision", i), true);
          g->name = c->name;
          lm.collision.push_back(std::move(*g));
        }
        for (std::size_t i = 0; i < link->visual_array.size(); ++i) {
          const auto& v = link->visual_array[i];
          if (!v || !v->geometry) continue;
          auto g = convertGeometry(*v->geometry, v->origin, collisionField(link->name, "visual", i), false);
          if (!g) continue;
          g->name = v->name;
          urdf::MaterialSharedPtr mat = v->material;
          if (mat && urdf.getMaterial(v->material_name)) mat = urdf.getMaterial(v->material_name);
          // A material that only names a texture leaves its colour at zero: the mesh's then.
          if (mat && (mat->color.r > 0 || mat->color.g > 0 || mat->color.b > 0 || mat->texture_filename.empty())) {
            g->rgba = {mat->color.r, mat->color.g, mat->color.b, mat->color.a};
            g->has_colour = true;
          }
          lm.visual.push_back(std::move(*g));
        }
        m.link_index_[lm.name] = index;
        m.links_.push_back(std::move(lm));
        for (const auto& j : link->child_joints) {
          JointModel jm;
          jm.name = j->name;
          jm.parent_link = index;
          jm.origin = toPose(j->parent_to_joint_origin_transform);
          jm.axis = Vec3(j->axis.x, j->axis.y, j->axis.z);
          const std::string field = "joint '" + j->name + "'";
          switch (j->type) {
            case urdf::Joint::REVOLUTE: jm.type = JointModel::Type::Revolute; break;
            case urdf::Joint::CONTINUOUS: jm.type = JointModel::Type::Continuous; break;
            case urdf::Joint::PRISMATIC: jm.type = JointModel::Type::Prismatic; break;
            case urdf::Joint::FIXED: jm.type = JointModel::Type::Fixed; break;
            default:
              warn(urdf_name_ + ": " + field +
                   ": floating and planar joints inside a URDF are not supported; treated as fixed");
              jm.type = JointModel::Type::Fixed;
          }
          if (jm.type != JointModel::Type::Fixed) {
            if (jm.axis.norm() < 1e-12) throw InputError(urdf_name_, field, "axis must be non-zero");
            jm.axis.normalize();
            for (int k = 0; k < 3; ++k)
              if (std::abs(jm.axis[k]) == 1.0) {
                jm.axis_index = k;
                jm.axis_sign = jm.axis[k];
              }
          }
          if (jm.type == JointModel::Type::Continuous) {
            jm.lower = -M_PI;
            jm.upper = M_PI;
          } else if (j->limits) {
            jm.lower = j->limits->lower;
            jm.upper = j->limits->upper;
          }
          // A <safety_controller>'s soft limits bound the joint within its hard limits, as MoveIt
          // reads a URDF (RobotModel's jointBoundsFromURDF): the original's IK and planners never
          // leave them (the Panda's joint 6 stays above -0.0175, not -0.0873).
          if (j->safety && (jm.type == JointModel::Type::Revolute || jm.type == JointModel::Type::Prismatic)) {
            jm.lower = j->limits ? std::max(jm.lower, j->safety->soft_lower_limit) : j->safety->soft_lower_limit;
            jm.upper = j->limits ? std::min(jm.upper, j->safety->soft_upper_limit) : j->safety->soft_upper_limit;
          }
          if (j->limits) {
            jm.max_velocity = j->limits->velocity;
            jm.max_effort = j->limits->effort;
          }
          if (jm.type != JointModel::Type::Fixed && jm.lower > jm.upper)
            throw InputError(urdf_name_, field + ".limit", "lower limit above upper limit");
          if (jm.type != JointModel::Type::Fixed) {
            jm.variable = static_cast<int>(m.variable_joints_.size());
            m.variable_joints_.push_back(static_cast<int>(m.joints_.size()));
          }
          if (j->mimic) {
            jm.mimic_multiplier = j->mimic->multiplier;
            jm.mimic_offset = j->mimic->offset;
          }
          const int joint_index = static_cast<int>(m.joints_.size());
          m.joint_index_[jm.name] = joint_index;
          m.joints_.push_back(std::move(jm));
          m.links_[static_cast<std::size_t>(index)].child_joints.push_back(joint_index);
          visit(urdf.getLink(j->child_link_name), joint_index);
          m.joints_[static_cast<std::size_t>(joint_index)].child_link =
              m.link_index_.at(j->child_link_name);
        }
      };
  visit(root, -1);
  // Joint i's child must be link i + 1 (depth-first order guarantees it).
  for (std::size_t i = 0; i < m.joints_.size(); ++i) MBM_ASSERT(m.joints_[i].child_link == static_cast<int>(i) + 1);

  // Mimic sources, once all joints are known.
  for (const auto& [name, j] : urdf.joints_) {
    if (!j->mimic) continue;
    const auto found = m.joint_index_.find(name);
    if (found == m.joint_index_.end())
      throw InputError(urdf_name_, "joint '" + name + "'", "not in the robot's tree (expected a joint between links reached from the root)");
    auto& jm = m.joints_[static_cast<std::size_t>(found->second)];
    const int src = m.jointIndex(j->mimic->joint_name);
    if (src < 0 || m.joint(src).variable < 0)
      throw InputError(urdf_name_, "joint '" + name + "'.mimic",
                       "mimics unknown or fixed joint '" + j->mimic->joint_name + "'");
    if (src == found->second) throw InputError(urdf_name_, "joint '" + name + "'.mimic", "mimics itself");
    if (m.joint(src).mimic_source >= 0)
      throw InputError(urdf_name_, "joint '" + name + "'.mimic", "mimics a mimic joint");
    jm.mimic_source = src;
  }
  m.virtual_joint_.child_link = m.links_.front().name;
}

namespace {

const char* attr(const tinyxml2::XMLElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? v : "";
}

}  // namespace

void RobotModelBuilder::parseSrdf(const std::string& text, const std::string& name) {
  RobotModel& m = *model_;
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(name, "", std::string("malformed SRDF (XML): ") + doc.ErrorStr());
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw InputError(name, "", "expected a <robot> root element");

  auto needLink = [&](const std::string& link, const std::string& field) {
    const int i = m.linkIndex(link);
    if (i < 0) throw InputError(name, field, "unknown link '" + link + "'");
    return i;
  };
  auto needJoint = [&](const std::string& joint, const std::string& field) {
    const int i = m.jointIndex(joint);
    if (i < 0) throw InputError(name, field, "unknown joint '" + joint + "'");
    return i;
  };

  if (const auto* vj = robot->FirstChildElement("virtual_joint")) {
    m.virtual_joint_.name = attr(vj, "name");
    m.virtual_joint_.type = attr(vj, "type");
    m.virtual_joint_.parent_frame = attr(vj, "parent_frame");
    m.virtual_joint_.child_link = attr(vj, "child_link");
    needLink(m.virtual_joint_.child_link, "virtual_joint.child_link");
  }

  // Groups: collect raw definitions first (subgroups may be defined later in the file).
  struct RawGroup {
    std::set<int> joints, links;
    std::vector<std::string> subgroups;
    std::vector<int> chain_tips;
    std::string chain_base;
  };
  std::map<std::string, RawGroup> raw;
  std::vector<std::string> order;
  // MoveIt's passive joints (top level; some SRDFs, the Panda's, put them inside a group).
  for (const auto* pj = robot->FirstChildElement("passive_joint"); pj; pj = pj->NextSiblingElement("passive_joint")) {
    const std::string joint = attr(pj, "name");
    const int j = m.jointIndex(joint);
    if (j >= 0) m.joints_[static_cast<std::size_t>(j)].passive = true;
    else if (joint != m.virtual_joint_.name)  // a passive virtual joint changes nothing here
      warn(name + ": passive_joint: unknown joint '" + joint + "', ignored");
  }
  for (const auto* g = robot->FirstChildElement("group"); g; g = g->NextSiblingElement("group")) {
    const std::string gname = attr(g, "name");
    const std::string field = "group '" + gname + "'";
    if (gname.empty()) throw InputError(name, "group", "missing name attribute");
    if (!raw.count(gname)) order.push_back(gname);
    RawGroup& rg = raw[gname];
    for (const auto* e = g->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "joint") {
        const int j = needJoint(attr(e, "name"), field + ".joint");
        rg.joints.insert(j);
        rg.links.insert(m.joint(j).child_link);
      } else if (tag == "link") {
        const int l = needLink(attr(e, "name"), field + ".link");
        rg.links.insert(l);
        if (m.link(l).parent_joint >= 0) rg.joints.insert(m.link(l).parent_joint);
      } else if (tag == "chain") {
        const int base = needLink(attr(e, "base_link"), field + ".chain.base_link");
        const int tip = needLink(attr(e, "tip_link"), field + ".chain.tip_link");
        std::vector<int> path;
        int l = tip;
        while (l >= 0 && l != base) {
          path.push_back(l);
          l = m.link(l).parent_link;
        }
        if (l != base)
          throw InputError(name, field + ".chain",
                           "link '" + m.link(base).name + "' is not an ancestor of '" +
                               m.link(tip).name + "'");
        rg.links.insert(base);
        for (int pl : path) {
          rg.links.insert(pl);
          rg.joints.insert(m.link(pl).parent_joint);
        }
        rg.chain_tips.push_back(tip);
        rg.chain_base = m.link(base).name;
      } else if (tag == "group") {
        rg.subgroups.push_back(attr(e, "name"));
      } else if (tag == "passive_joint") {
        const int j = needJoint(attr(e, "name"), field + ".passive_joint");
        rg.joints.insert(j);
        m.joints_[static_cast<std::size_t>(j)].passive = true;
      }
    }
  }
  // Resolve subgroups recursively.
  std::function<void(const std::string&, RawGroup&, std::set<std::string>&)> merge =
      [&](const std::string& gname, RawGroup& into, std::set<std::string>& seen) {
        if (!seen.insert(gname).second)
          throw InputError(name, "group '" + gname + "'", "subgroups form a cycle");
        auto it = raw.find(gname);
        if (it == raw.end()) throw InputError(name, "group", "unknown subgroup '" + gname + "'");
        RawGroup& g = it->second;
        for (const auto& sub : g.subgroups) {
          RawGroup tmp;
          merge(sub, tmp, seen);
          into.joints.insert(tmp.joints.begin(), tmp.joints.end());
          into.links.insert(tmp.links.begin(), tmp.links.end());
          into.chain_tips.insert(into.chain_tips.end(), tmp.chain_tips.begin(), tmp.chain_tips.end());
        }
        into.joints.insert(g.joints.begin(), g.joints.end());
        into.links.insert(g.links.begin(), g.links.end());
        into.chain_tips.insert(into.chain_tips.end(), g.chain_tips.begin(), g.chain_tips.end());
        if (into.chain_base.empty()) into.chain_base = g.chain_base;
        seen.erase(gname);
      };
  for (const auto& gname : order) {
    RawGroup full;
    std::set<std::string> seen;
    merge(gname, full, seen);
    GroupModel gm;
    gm.name = gname;
    gm.subgroups = raw[gname].subgroups;
    gm.chain_base = full.chain_base;
    gm.joints.assign(full.joints.begin(), full.joints.end());
    gm.links.assign(full.links.begin(), full.links.end());
    for (int j : gm.joints)
      if (m.joint(j).isActive()) {
        gm.active_joints.push_back(j);
        gm.variables.push_back(m.joint(j).variable);
      }
    if (!full.chain_tips.empty()) {
      gm.tips = full.chain_tips;
    } else {
      // End links: links of the group with no descendant in the group.
      for (int l : gm.links) {
        bool has_descendant = false;
        for (int o : gm.links) {
          for (int a = m.link(o).parent_link; a >= 0 && !has_descendant; a = m.link(a).parent_link)
            if (a == l) has_descendant = true;
          if (has_descendant) break;
        }
        if (!has_descendant) gm.tips.push_back(l);
      }
    }
    m.groups_.push_back(std::move(gm));
  }
  // Passive joints are never active: recompute active lists now that all are marked.
  for (auto& gm : m.groups_) {
    gm.active_joints.clear();
    gm.variables.clear();
    for (int j : gm.joints)
      if (m.joint(j).isActive()) {
        gm.active_joints.push_back(j);
        gm.variables.push_back(m.joint(j).variable);
      }
  }

  for (const auto* s = robot->FirstChildElement("group_state"); s;
       s = s->NextSiblingElement("group_state")) {
    GroupState gs;
    gs.name = attr(s, "name");
    gs.group = attr(s, "group");
    const std::string field = "group_state '" + gs.name + "'";
    if (!m.findGroup(gs.group)) throw InputError(name, field, "unknown group '" + gs.group + "'");
    for (const auto* j = s->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
      needJoint(attr(j, "name"), field + ".joint");
      gs.values[attr(j, "name")] = j->DoubleAttribute("value");
    }
    m.group_states_.push_back(std::move(gs));
  }
  for (const auto* e = robot->FirstChildElement("end_effector"); e;
       e = e->NextSiblingElement("end_effector")) {
    EndEffector ee{attr(e, "name"), attr(e, "group"), attr(e, "parent_link"), attr(e, "parent_group")};
    needLink(ee.parent_link, "end_effector '" + ee.name + "'.parent_link");
    m.end_effectors_.push_back(std::move(ee));
  }
  std::set<std::string> unknown_links;
  std::size_t ignored_pairs = 0;
  for (const auto* d = robot->FirstChildElement("disable_collisions"); d;
       d = d->NextSiblingElement("disable_collisions")) {
    const std::string a = attr(d, "link1"), b = attr(d, "link2");
    const int ia = m.linkIndex(a), ib = m.linkIndex(b);
    if (ia < 0 || ib < 0) {
      // MoveIt ignores pairs naming links the URDF lacks; so do we, with one warning.
      if (ia < 0) unknown_links.insert(a);
      if (ib < 0) unknown_links.insert(b);
      ++ignored_pairs;
      continue;
    }
    m.disabled_.insert({std::min(ia, ib), std::max(ia, ib)});
  }
  if (ignored_pairs > 0) {
    std::string names;
    for (const auto& n : unknown_links) names += (names.empty() ? "" : ", ") + n;
    warnOnce(name + "#disable_collisions",
             name + ": disable_collisions: " + std::to_string(ignored_pairs) +
                 " pairs name links the URDF lacks (" + names + "); ignored");
  }
}

void RobotModelBuilder::computeDefaults() {
  RobotModel& m = *model_;
  m.default_positions_.assign(m.variable_joints_.size(), 0.0);
  for (std::size_t v = 0; v < m.variable_joints_.size(); ++v) {
    const JointModel& j = m.joint(m.variable_joints_[v]);
    if (0.0 < j.lower || 0.0 > j.upper) m.default_positions_[v] = 0.5 * (j.lower + j.upper);
  }
}

void RobotModelBuilder::applyLimits(const fs::path& file) {
  RobotModel& m = *model_;
  const Yaml doc = Yaml::loadFile(file);
  const Yaml limits = doc["joint_limits"];
  if (!limits.defined()) return;
  for (const std::string& jname : limits.keys()) {
    const Yaml l = limits[jname];
    const int j = m.jointIndex(jname);
    if (j < 0) {
      warnOnce(file.string() + "#" + jname,
               file.string() + ": joint_limits." + jname + ": unknown joint, ignored");
      continue;
    }
    JointModel& jm = m.joints_[static_cast<std::size_t>(j)];
    l.warnUnknownKeys({"has_position_limits", "min_position", "max_position",
                       "has_velocity_limits", "max_velocity", "has_acceleration_limits",
                       "max_acceleration", "has_jerk_limits", "max_jerk", "has_effort_limits",
                       "max_effort", "angle_wraparound"});
    if (l["has_position_limits"].asBool(false) && jm.type != JointModel::Type::Continuous) {
      jm.lower = l["min_position"].asDouble(jm.lower);
      jm.upper = l["max_position"].asDouble(jm.upper);
      if (jm.lower > jm.upper) l.fail("min_position above max_position");
    }
    if (l["has_velocity_limits"].asBool(false)) jm.max_velocity = l["max_velocity"].asDouble(jm.max_velocity);
    if (l["has_acceleration_limits"].asBool(false))
      jm.max_acceleration = l["max_acceleration"].asDouble(jm.max_acceleration);
  }
}

void RobotModelBuilder::readKinematics(const fs::path& file) {
  const Yaml doc = Yaml::loadFile(file);
  if (!doc.isMap()) return;
  for (const std::string& group : doc.keys()) {
    const Yaml g = doc[group];
    if (!g.isMap()) continue;
    auto& out = model_->kinematics_[group];
    for (const std::string& k : g.keys())
      if (g[k].isScalar()) out[k] = g[k].asString();
  }
}

void RobotModelBuilder::applyDefaultState(const RobotDescription& d) {
  RobotModel& m = *model_;
  for (const auto& [jname, value] : d.default_state) {
    const int v = m.variableIndex(jname);
    if (v < 0)
      throw InputError(d.source.string(), "robot_state.joint_state.name",
                       "unknown joint '" + jname + "' for robot '" + m.name_ + "'");
    m.default_positions_[static_cast<std::size_t>(v)] = value;
  }
}

int RobotModel::linkIndex(const std::string& name) const {
  auto it = link_index_.find(name);
  return it == link_index_.end() ? -1 : it->second;
}

int RobotModel::jointIndex(const std::string& name) const {
  auto it = joint_index_.find(name);
  return it == joint_index_.end() ? -1 : it->second;
}

int RobotModel::requireLink(const std::string& name) const {
  const int i = linkIndex(name);
  if (i < 0) throw InputError("robot " + name_ + ": unknown link '" + name + "'");
  return i;
}

int RobotModel::variableIndex(const std::string& joint_name) const {
  const int j = jointIndex(joint_name);
  return j < 0 ? -1 : joint(j).variable;
}

const GroupModel* RobotModel::findGroup(const std::string& name) const {
  for (const auto& g : groups_)
    if (g.name == name) return &g;
  return nullptr;
}

const GroupModel& RobotModel::group(const std::string& name) const {
  if (const GroupModel* g = findGroup(name)) return *g;
  std::string known;
  for (const auto& g : groups_) known += (known.empty() ? "" : ", ") + g.name;
  throw InputError("robot '" + name_ + "': unknown group '" + name + "' (known: " +
                   (known.empty() ? "none, no SRDF" : known) + ")");
}

bool RobotModel::collisionDisabled(int a, int b) const {
  return disabled_.count({std::min(a, b), std::max(a, b)}) > 0;
}

std::shared_ptr<const RobotModel> RobotModel::fromStrings(const std::string& urdf,
                                                          const std::string& srdf,
                                                          const ResourceResolver& resolver,
                                                          const std::string& urdf_name) {
  RobotModelBuilder b(resolver, urdf_name);
  return b.build(urdf, srdf, "robot.srdf");
}

std::shared_ptr<const RobotModel> RobotModel::load(const RobotDescription& d,
                                                   const ResourceResolver& resolver,
                                                   bool visual_meshes) {
  RobotModelBuilder b(resolver, d.urdf.string(), visual_meshes);
  const std::string srdf = d.srdf.empty() ? std::string() : readTextFile(d.srdf);
  auto model = b.build(readTextFile(d.urdf), srdf, d.srdf.string());
  if (!d.limits.empty()) b.applyLimits(d.limits);
  if (!d.kinematics.empty()) b.readKinematics(d.kinematics);
  // SRDF group states named "ready"/"home" are not applied: the description's robot_state is
  // the default, as in the original.
  b.applyDefaultState(d);
  model->description_ = d;
  return model;
}

RobotDescription loadRobotDescription(const fs::path& file, const ResourceResolver& resolver) {
  const Yaml doc = Yaml::loadFile(file);
  if (!doc.isMap()) doc.failExpected("a robot description (a map with 'urdf')");
  doc.warnUnknownKeys({"urdf", "srdf", "kinematics", "limits", "robot_state", "name"});
  RobotDescription d;
  d.source = file;
  auto resolveField = [&](const char* key, bool required) -> fs::path {
    const Yaml v = required ? doc.required(key, "a URDF file or package:// URI") : doc[key];
    if (!v.defined()) return {};
    const std::string uri = v.asString();
    std::vector<fs::path> tried;
    fs::path p = resolver.tryResolve(uri, file, &tried);
    if (p.empty()) {
      std::string where;
      for (std::size_t i = 0; i < tried.size(); ++i) where += (i ? ", " : "") + tried[i].string();
      if (tried.empty()) where = "no package folders (set MBM_PACKAGE_PATH or pass --packages)";
      v.fail("cannot resolve '" + uri + "'; tried: " + where);
    }
    return p;
  };
  for (const char* key : {"urdf", "srdf"})
    if (doc[key].defined() && fs::path(doc[key].asString()).extension() == ".xacro")
      doc[key].fail("'" + doc[key].asString() +
                    "' is a xacro file, which needs ROS; mbm reads plain URDF/SRDF: expand it once "
                    "with xacro, or name a flattened file");
  d.urdf = resolveField("urdf", true);
  d.srdf = resolveField("srdf", false);
  d.kinematics = resolveField("kinematics", false);
  d.limits = resolveField("limits", false);
  const Yaml js = doc["robot_state"]["joint_state"];
  if (js.defined()) {
    const auto names = js.required("name", "a list of joint names").asStrings();
    const auto pos = js.required("position", "a list of numbers").asDoubles();
    if (names.size() != pos.size())
      js["position"].fail("expected " + std::to_string(names.size()) + " numbers (one per name), got " +
                          std::to_string(pos.size()));
    for (std::size_t i = 0; i < names.size(); ++i) d.default_state.emplace_back(names[i], pos[i]);
  }
  return d;
}

std::vector<std::string> builtinRobots() {
  std::vector<std::string> out;
  std::error_code ec;
  const fs::path dir = builtinAssetsDir() / "robots";
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (fs::exists(e.path() / (name + ".yaml"))) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

RobotModelPtr loadRobot(const std::string& robot, const ResourceResolver& resolver,
                        bool visual_meshes) {
  const fs::path builtin = builtinAssetsDir() / "robots" / robot / (robot + ".yaml");
  if (robot.find('/') == std::string::npos && robot.find('.') == std::string::npos) {
    if (!fs::exists(builtin)) {
      std::string known;
      for (const auto& n : builtinRobots()) known += (known.empty() ? "" : ", ") + n;
      throw InputError("--robot", "", "'" + robot + "' is neither a file nor a built-in robot (built-in: " +
                                          known + ")");
    }
    return RobotModel::load(loadRobotDescription(builtin, resolver), resolver, visual_meshes);
  }
  const fs::path file = resolver.resolve(robot);
  const std::string ext = file.extension().string();
  if (ext == ".urdf" || ext == ".URDF" || ext == ".xml") {
    RobotDescription d;
    d.urdf = file;
    fs::path srdf = file;
    srdf.replace_extension(".srdf");
    if (fs::exists(srdf)) d.srdf = srdf;
    return RobotModel::load(d, resolver, visual_meshes);
  }
  return RobotModel::load(loadRobotDescription(file, resolver), resolver, visual_meshes);
}

}  // namespace mbm
