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
// Everything else is OMPL's: the state sampler (seeded), goal sampling (PlannerInputStates),
// the range parameter (0: a fifth of the space's extent, as OMPL's SelfConfig), the solution
// path and planner data.
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include <memory>
#include <vector>

namespace mbm {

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

 private:
  /// Vertices up to which nearest() scans a tree; past them it asks the tree's GNAT.
  static constexpr std::size_t kLinearLimit = 256;

  struct Tree {
    std::vector<double> q;     // dim values per vertex
    std::vector<int> parent;   // -1 for a root
    bool start = true;
    std::shared_ptr<ompl::NearestNeighbors<int>> nn;  // vertex indices, once the tree is large
    std::size_t size() const { return parent.size(); }
  };
  int nearest(Tree& t, const double* x);
  double distance(const double* a, const double* b) const;
  /// The squared distance, or some value >= `stop` once the sum passes it.
  double squaredDistance(const double* a, const double* b, double stop) const;
  int add(Tree& t, const double* x, int parent) const;
  void freeStates();

  double range_ = 0.0;
  unsigned dim_ = 0;
  std::vector<char> wraps_;  // per dimension: a continuous joint (angles wrap at +-pi)
  Tree start_, goal_;
  ompl::base::StateSamplerPtr sampler_;
  ompl::base::State *a_ = nullptr, *b_ = nullptr, *c_ = nullptr;  // scratch
  std::pair<int, int> connection_{-1, -1};
  std::vector<double> query_;  // the state nearest() looks for (GNAT's element -1)
};

}  // namespace mbm
