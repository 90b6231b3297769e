#include <mbm/path_certificate.h>
#include <mbm/robot_model.h>

#include "self_table.h"
#include "world_impl.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mbm {

namespace {

// How fast each robot body can move: the joints above its link, each with the factor its
// joint value's change is multiplied by (R_Lj of the header).
struct Term {
  int joint;     // the joint whose motion moves the body
  int variable;  // the variable whose change moves it (a mimic joint's source's)
  double factor;  // the chain bound R_Lj times the mimic multiplier
  double mult;    // the mimic multiplier (1 for others)
  bool revolute;  // else prismatic: moves the body by its change
  int body;       // the robot body it moves (for a pair's terms: which of the two)
};
struct BodyReach {
  std::vector<Term> terms;
};

std::vector<BodyReach> reachOf(const CollisionWorldImpl& w) {
  const RobotModel& m = *w.model;
  std::vector<BodyReach> out(w.robot_bodies.size());
  for (std::size_t i = 0; i < w.robot_bodies.size(); ++i) {
    const RobotBody& rb = w.robot_bodies[i];
    // From the link's frame origin: its bounding sphere, then the chain upwards.
    double d = rb.sphere_center.norm() + rb.sphere_radius;
    for (int link = rb.link; link >= 0;) {
      const int k = m.links()[static_cast<std::size_t>(link)].parent_joint;
      if (k < 0) break;
      const JointModel& j = m.joints()[static_cast<std::size_t>(k)];
      if (j.type != JointModel::Type::Fixed && j.variable >= 0) {
        int var = j.variable;
        double mult = 1.0;
        if (j.mimic_source >= 0) {
          var = m.joints()[static_cast<std::size_t>(j.mimic_source)].variable;
          mult = std::abs(j.mimic_multiplier);
        }
        // A revolute joint's axis passes through the child frame's origin, which is where the
        // chain's distance bound is measured from; a prismatic joint moves everything below it
        // by its own change.
        const double factor = j.type == JointModel::Type::Prismatic ? 1.0 : d;
        if (var >= 0)
          out[i].terms.push_back({k, var, mult * factor, mult, j.type != JointModel::Type::Prismatic, static_cast<int>(i)});
      }
      d += j.origin.translation().norm();
      if (j.type == JointModel::Type::Prismatic) d += std::max(std::abs(j.lower), std::abs(j.upper));
      link = j.parent_link;
    }
  }
  return out;
}

// Two bodies' distance does not change when joints above both of them move (it is the same
// in their common ancestor's frame): a pair's relative speed needs only the joints above one
// of them and not the other.
std::vector<BodyReach> pairReachOf(const CollisionWorldImpl& w, const std::vector<BodyReach>& bodies) {
  std::vector<BodyReach> out;
  out.reserve(w.self_pairs.size());
  auto above = [](const BodyReach& r, int joint) {
    return std::any_of(r.terms.begin(), r.terms.end(), [&](const Term& t) { return t.joint == joint; });
  };
  for (const BodyPair& p : w.self_pairs) {
    const BodyReach& a = bodies[static_cast<std::size_t>(p.a)];
    const BodyReach& b = bodies[static_cast<std::size_t>(p.b)];
    BodyReach r;
    for (const Term& t : a.terms)
      if (!above(b, t.joint)) r.terms.push_back(t);
    for (const Term& t : b.terms)
      if (!above(a, t.joint)) r.terms.push_back(t);
    out.push_back(std::move(r));
  }
  return out;
}

double speedOf(const BodyReach& r, const VecX& delta) {
  double m = 0.0;
  for (const Term& t : r.terms) m += std::abs(delta[t.variable]) * t.factor;
  return m;
}



class Certifier {
 public:
  Certifier(const CollisionWorld& world, const GroupModel& group, KinematicState& state, const CertifyOptions& options)
      : w_(world.impl()), group_(group), state_(state), options_(options), reach_(reachOf(w_)), pair_reach_(pairReachOf(w_, reach_)),
        pad_(world.options().padding), check_self_(world.options().check_self),
        check_world_(world.options().check_world), speed_(w_.robot_bodies.size(), 0.0),
        pair_speed_(w_.self_pairs.size(), 0.0), body_until_(w_.robot_bodies.size(), 0.0),
        pair_until_(w_.self_pairs.size(), 0.0),
        world_hit_(w_.robot_bodies.size(), -1) {
    wraps_.resize(static_cast<std::size_t>(state_.positions().size()), 0);
    for (const JointModel& j : w_.model->joints())
      if (j.variable >= 0 && j.wraps()) wraps_[static_cast<std::size_t>(j.variable)] = 1;
  }

  PathCertificate run(const std::vector<VecX>& path) {
    cert_.certified = true;
    if (path.empty()) return cert_;
    // Every body's clearance at the first and the last state (bodies that do not move too).
    clearances(path.front());
    for (std::size_t s = 0; s + 1 < path.size() && cert_.certified; ++s) segment(path[s], path[s + 1], s);
    if (cert_.certified) clearances(path.back());
    return cert_;
  }

 private:
  void clearances(const VecX& q) {
    state_.setGroupPositions(group_, q.data());
    forwardKinematics(*w_.model, state_);
    ++cert_.states;
    if (!check_world_) return;
    for (std::size_t i = 0; i < w_.robot_bodies.size(); ++i) {
      const double cap = (std::isfinite(cert_.min_clearance) ? cert_.min_clearance : 1e3) + pad_;
      cert_.min_clearance = std::min(cert_.min_clearance, bodyWorldDistance(i, cap) - pad_);
    }
  }

  // Conservative advancement along a -> b, each body and pair measured only when the
  // interval its last clearance certifies runs out (lazily: far bodies are measured rarely).
  void segment(const VecX& a, const VecX& b, std::size_t index) {
    state_.setGroupPositions(group_, a.data());
    const VecX pa = state_.positions();
    state_.setGroupPositions(group_, b.data());
    delta_ = state_.positions() - pa;
    for (Eigen::Index v = 0; v < delta_.size(); ++v)
      if (wraps_[static_cast<std::size_t>(v)]) delta_[v] = detail::SelfTable::wrapAngle(delta_[v]);
    for (std::size_t i = 0; i < reach_.size(); ++i) speed_[i] = speedOf(reach_[i], delta_);
    for (std::size_t i = 0; i < pair_reach_.size(); ++i) pair_speed_[i] = speedOf(pair_reach_[i], delta_);
    const double inf = std::numeric_limits<double>::infinity();
    std::fill(body_until_.begin(), body_until_.end(), inf);
    std::fill(pair_until_.begin(), pair_until_.end(), inf);
    double t = 0.0;
    bool first = true;
    for (;;) {
      if (!first && ++cert_.states > options_.max_states) {
        fail("certification needed more than " + std::to_string(options_.max_states) +
             " measured states (the path runs too close to something)");
      }
      if (cert_.certified) {
        state_.positions() = pa + t * delta_;
        forwardKinematics(*w_.model, state_);
        // Who needs measuring: everyone that moves at the segment's start, then those whose
        // certified interval ends here.
        const double due = t + 1e-12;
        if (check_world_)
          for (std::size_t i = 0; i < speed_.size() && cert_.certified; ++i)
            if (speed_[i] > 0.0 && (first || body_until_[i] <= due)) measureBody(i, t);
        if (check_self_)
          for (std::size_t k = 0; k < pair_speed_.size() && cert_.certified; ++k)
            if (pair_speed_[k] > 0.0 && (first || pair_until_[k] <= due)) measurePair(k, t);
      }
      if (!cert_.certified) {
        cert_.segment = index;
        cert_.at = t;
        return;
      }
      first = false;
      double next = 1.0;
      for (double u : body_until_) next = std::min(next, u);
      for (double u : pair_until_) next = std::min(next, u);
      if (next >= 1.0) return;
      t = next;
    }
  }

  // How far (in the segment's parameter) a clearance d certifies, for terms moving at most
  // `speed` (m per unit of t): d / speed, or, with the distances to the joint axes at this
  // state (A: the speed now; it grows at most speed * S / 2 per unit, S the joints' changes),
  // the root of A h + (speed S / 2) h^2 = d, whichever is longer.
  double horizon(const BodyReach& r, double speed, double d) const {
    double A = 0.0, S = 0.0;
    for (const Term& term : r.terms) {
      const double dq = std::abs(delta_[term.variable]) * term.mult;
      if (dq == 0.0) continue;
      if (!term.revolute) {
        A += dq;
        continue;
      }
      const RobotBody& rb = w_.robot_bodies[static_cast<std::size_t>(term.body)];
      const JointModel& j = w_.model->joints()[static_cast<std::size_t>(term.joint)];
      const Pose& child = state_.linkPose(j.child_link);
      const Vec3 u = child.linear() * j.axis;
      const Vec3 v = state_.linkPose(rb.link) * rb.sphere_center - child.translation();
      A += dq * ((v - v.dot(u) * u).norm() + rb.sphere_radius);
      S += dq;
    }
    const double B = 0.5 * speed * S;
    const double quadratic = 2.0 * d / (A + std::sqrt(A * A + 4.0 * B * d));
    return std::max(d / speed, quadratic);
  }

  void measureBody(std::size_t i, double t) {
    // Needed: a clearance that covers the rest of the segment, and any below the smallest so
    // far (so min_clearance is exact at the measured states).
    const double cap =
        std::max(speed_[i] * (1.0 - t), std::isfinite(cert_.min_clearance) ? cert_.min_clearance : 1e3) + pad_;
    const double d = bodyWorldDistance(i, cap) - pad_;
    cert_.min_clearance = std::min(cert_.min_clearance, d);
    if (d < options_.contact_clearance) {
      fail(bodyName(i) + " within " + num(d) + " m of " + worldName(i));
      return;
    }
    body_until_[i] = t + horizon(reach_[i], speed_[i], d);
  }

  void measurePair(std::size_t k, double t) {
    const BodyPair& p = w_.self_pairs[k];
    const double cap = pair_speed_[k] * (1.0 - t) + pad_ + 1e-3;
    const double d = selfDistance(p, cap) - pad_;
    cert_.min_self_clearance = std::min(cert_.min_self_clearance, d);
    if (d < options_.contact_clearance) {
      fail(bodyName(static_cast<std::size_t>(p.a)) + " within " + num(d) + " m of " +
           bodyName(static_cast<std::size_t>(p.b)));
      return;
    }
    pair_until_[k] = t + horizon(pair_reach_[k], pair_speed_[k], d);
  }

  // Distance (m) from robot body i to the world (its tested pairs and the octomap), up to cap.
  double bodyWorldDistance(std::size_t i, double cap) {
    world_hit_[i] = -1;
    double best = detail::bodyObjectsDistance(w_, i, state_, cap, &world_hit_[i]);
    if (w_.octomap && w_.octomap_checked[i]) {
      const double d = detail::octomapBodyDistance(w_, i, state_, best);
      if (d < best) {
        best = d;
        world_hit_[i] = w_.octomap_body;
      }
    }
    return best;
  }

  double selfDistance(const BodyPair& p, double cap) {
    const RobotBody& ra = w_.robot_bodies[static_cast<std::size_t>(p.a)];
    const RobotBody& rb = w_.robot_bodies[static_cast<std::size_t>(p.b)];
    const Pose& la = state_.linkPose(ra.link);
    const Pose& lb = state_.linkPose(rb.link);
    if ((la * ra.sphere_center - lb * rb.sphere_center).norm() - ra.sphere_radius - rb.sphere_radius >= cap) return cap;
    double best = cap;
    for (int ga = ra.first; ga < ra.last; ++ga) {
      const detail::Geom& g = *w_.robot_geoms[static_cast<std::size_t>(ga)].geom;
      const btTransform ta = detail::toBt(la * g.local);
      for (int gb = rb.first; gb < rb.last; ++gb) {
        const detail::Geom& h = *w_.robot_geoms[static_cast<std::size_t>(gb)].geom;
        best = std::min(best, detail::pairDistance(g, ta, h, detail::toBt(lb * h.local), best));
      }
    }
    return best;
  }

  std::string bodyName(std::size_t robot_body) const {
    return w_.bodies[static_cast<std::size_t>(w_.robot_bodies[robot_body].body)].name;
  }
  std::string worldName(std::size_t robot_body) const {
    const int b = world_hit_[robot_body];
    return b >= 0 ? w_.bodies[static_cast<std::size_t>(b)].name : std::string("the world");
  }
  static std::string num(double v) {
    std::ostringstream s;
    s.precision(3);
    s << v;
    return s.str();
  }
  void fail(const std::string& why) {
    cert_.certified = false;
    cert_.message = why;
  }

  const CollisionWorldImpl& w_;
  const GroupModel& group_;
  KinematicState& state_;
  const CertifyOptions& options_;
  const std::vector<BodyReach> reach_;
  const std::vector<BodyReach> pair_reach_;  // per self pair: the joints that move one against the other
  const double pad_;
  const bool check_self_, check_world_;
  std::vector<char> wraps_;
  std::vector<double> speed_;       // per robot body: M_L of the current segment (m per unit of t)
  std::vector<double> pair_speed_;  // per self pair: their relative speed bound
  std::vector<double> body_until_;  // per robot body: where its last clearance stops certifying
  std::vector<double> pair_until_;  // per self pair: the same
  VecX delta_;                      // the current segment's change of every variable
  std::vector<int> world_hit_;   // per robot body: the world body nearest (index into bodies)
  PathCertificate cert_;
};

}  // namespace

PathCertificate certifyPath(const CollisionWorld& world, const GroupModel& group, KinematicState& state,
                            const std::vector<VecX>& path, const CertifyOptions& options) {
  return Certifier(world, group, state, options).run(path);
}

}  // namespace mbm
