// Internal: mbm::RRTConnect, mbm's own RRTConnect (the planner registry's "mbm::RRTConnect").
//
// OMPL's RRTConnect (Kuffner and LaValle 2000) with the work laid out for checking many states at
// once (CollisionContext::firstCollision through the motion validator):
//  - a new state of either tree is checked as part of the motion that reaches it, from the tree
//    outward (OMPL's goal tree checks it on its own first, one exact check per sample);
//  - the connect step checks the whole line to the other tree's new state in one motion check,
//    in order, stopping at the first colliding state, then adds a vertex every `range` along
//    the part found free (OMPL checks each range-long step on its own);
//  - nearest neighbours by a linear scan over each tree's states stored side by side while a
//    tree is small (the trees of most problems hold tens to hundreds of states), through OMPL's
//    GNAT (as OMPL's RRTConnect) once it holds kLinearLimit vertices.
// And four choices after VAMP's RRTConnect (Thomason et al. 2024), each a parameter:
//  - `direct` (1): the straight motion from the start to the first goal is tried first;
//  - `balanced` (1): each iteration grows the tree with fewer vertices (ties: in turn), else the
//    trees take turns as in OMPL;
//  - `dynamic_domain` (0: off): dynamic-domain sampling (Yershova et al. 2005): a vertex whose
//    extension failed gets this radius, and a sample farther than its nearest vertex's radius is
//    drawn again; the radius grows by 0.01 % after each successful extension from it and shrinks
//    by as much (to at least 1.0) after each failed one. Off by default: on the shared Panda
//    problems it does not pay (radius 4, VAMP's: 12 % slower in median; 6 to 12: the same);
//  - `halton` (1): samples from a Halton sequence (one prime per dimension), shifted by a
//    random offset drawn from the seeded sampler (a Cranley–Patterson rotation), else OMPL's
//    uniform sampler.
// Everything else is OMPL's: goal sampling (PlannerInputStates), the range parameter (0: a fifth
// of the space's extent, as OMPL's SelfConfig), the solution path and planner data.
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace mbm {

namespace detail {
struct RadicalInverse;  // batch_rrt_connect.cpp
}

/// Per dimension of `space`, whether it is a continuous joint whose angle wraps at +-pi (mbm's
/// group state spaces; all false for other spaces). Defined in planning.cpp.
std::vector<char> wrappingDimensions(const ompl::base::StateSpace& space);

class BatchRRTConnect : public ompl::base::Planner {
 public:
  explicit BatchRRTConnect(const ompl::base::SpaceInformationPtr& si);
  ~BatchRRTConnect() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  void setRange(double range) { range_ = range; }
  double getRange() const { return range_; }
  void setDirect(bool on) { direct_ = on; }
  bool getDirect() const { return direct_; }
  void setBalanced(bool on) { balanced_ = on; }
  bool getBalanced() const { return balanced_; }
  void setDynamicDomain(double radius) { dd_radius_ = radius; }
  double getDynamicDomain() const { return dd_radius_; }
  void setHalton(bool on) { use_halton_ = on; }
  bool getHalton() const { return use_halton_; }

 private:
  /// Vertices up to which nearest() scans a tree; past them it asks the tree's GNAT.
  static constexpr std::size_t kLinearLimit = 256;

  struct Tree {
    std::vector<double> q;     // dim values per vertex
    std::vector<int> parent;   // -1 for a root
    std::vector<double> radius;  // per vertex: its dynamic domain (infinity: none yet)
    bool start = true;
    std::shared_ptr<ompl::NearestNeighbors<int>> nn;  // vertex indices, once the tree is large
    std::size_t size() const { return parent.size(); }
  };
  /// Vertex v's values.
  const double* at(const Tree& t, int v) const { return t.q.data() + static_cast<std::size_t>(v) * dim_; }
  int nearest(Tree& t, const double* x);
  double distance(const double* a, const double* b) const;
  /// The squared distance, or some value >= `stop` once the sum passes it.
  double squaredDistance(const double* a, const double* b, double stop) const;
  int add(Tree& t, const double* x, int parent) const;
  void freeStates();
  /// The next sample into `out` (values of a state).
  void sample(double* out);
  /// Solved with the path through the trees' vertices `in_start` and `in_goal` (the same state,
  /// or joined by a valid motion) when their roots make a valid start–goal pair.
  bool finish(int in_start, int in_goal, const ompl::base::GoalSampleableRegion& goal, bool same);

  double range_ = 0.0;
  bool direct_ = true, balanced_ = true, use_halton_ = true;
  bool finite_bounds_ = true;  // Halton samples need them
  double dd_radius_ = 0.0;
  static constexpr double kDdAlpha = 1e-4, kDdMinRadius = 1.0;
  std::vector<double> lo_, width_, shift_;  // the space's bounds; the Halton sequence's offset
  const std::vector<detail::RadicalInverse>* halton_ = nullptr;  // per dimension
  std::uint64_t halton_index_ = 0;
  unsigned dim_ = 0;
  std::vector<char> wraps_;  // per dimension: a continuous joint (angles wrap at +-pi)
  Tree start_, goal_;
  ompl::base::StateSamplerPtr sampler_;
  ompl::base::State *a_ = nullptr, *b_ = nullptr, *c_ = nullptr;  // scratch
  std::pair<int, int> connection_{-1, -1};
  std::vector<double> query_;  // the state nearest() looks for (GNAT's element -1)
};

}  // namespace mbm
