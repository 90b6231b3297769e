// Internal (engine only): forward kinematics of a model as precomputed steps, shared by the
// scalar forward kinematics (kinematics.cpp) and the batched one of the sphere layer
// (engine/collision/sphere_kernel.h), which must compute the same bits.
#pragma once

#include <mbm/robot_model.h>

#include <vector>

namespace mbm::detail {

/// Forward kinematics of one model as a list of steps, one per joint, with what can be known
/// beforehand: the exact non-zero entries of each joint origin's rotation and translation
/// (URDF origins are mostly rotations about one axis, with exact zeros elsewhere), so that the
/// parent's pose times the origin's costs only the products that are not multiplications by
/// zero; and each joint's data in one small record (the JointModel is large and cold).
struct FkProgram {
  enum Kind { kFixed, kFrameAxis, kOffAxis, kPrismatic };
  struct Step {
    int parent = 0, child = 0;
    int kind = kFixed;
    int turn = -1;  // kFrameAxis: its index in `revolute` (its sine and cosine)
    int a = 2, b = 0, d = 1;   // revolute about frame axis a: the other two, in order
    int count[3] = {0, 0, 0};  // per column of the origin's rotation: its non-zero entries
    int row[3][3] = {};
    double value[3][3] = {};
    int tcount = 0;  // the origin translation's non-zero entries
    int trow[3] = {};
    double tvalue[3] = {};
    double slide[3] = {};  // prismatic: the axis in the parent frame (origin rotation * axis)
  };
  struct Value {  // how a joint's value comes from the state's positions
    int variable = -1;  // -1: fixed (0)
    int source = -1;    // mimic: the source joint's variable
    double multiplier = 1.0, offset = 0.0;
  };
  std::vector<Step> steps;     // per joint, in the model's joint order
  std::vector<Value> values;   // per joint
  std::vector<int> revolute;   // the joints that turn about a frame axis: they need sin, cos
  std::vector<double> sign;    // per joint in `revolute`: its axis sign

  explicit FkProgram(const RobotModel& model) {
    for (const JointModel& j : model.joints()) {
      const bool turns = j.type == JointModel::Type::Revolute || j.type == JointModel::Type::Continuous;
      Step st;
      if (turns && j.axis_index >= 0) {
        st.turn = static_cast<int>(revolute.size());
        revolute.push_back(static_cast<int>(steps.size()));
        sign.push_back(j.axis_sign);
      }
      st.parent = j.parent_link;
      st.child = j.child_link;
      st.kind = j.type == JointModel::Type::Prismatic ? kPrismatic
                : !turns                               ? kFixed
                : j.axis_index >= 0                    ? kFrameAxis
                                                       : kOffAxis;
      if (j.axis_index >= 0) {
        st.a = j.axis_index;
        st.b = (st.a + 1) % 3;
        st.d = (st.a + 2) % 3;
      }
      const Mat3& O = j.origin.linear();
      for (int k = 0; k < 3; ++k)
        for (int r = 0; r < 3; ++r)
          if (O(r, k) != 0.0) {
            st.row[k][st.count[k]] = r;
            st.value[k][st.count[k]++] = O(r, k);
          }
      const Vec3& t = j.origin.translation();
      for (int r = 0; r < 3; ++r)
        if (t[r] != 0.0) {
          st.trow[st.tcount] = r;
          st.tvalue[st.tcount++] = t[r];
        }
      const Vec3 slide = O * j.axis;
      for (int r = 0; r < 3; ++r) st.slide[r] = slide[r];
      steps.push_back(st);
      Value v;
      v.variable = j.variable;
      if (j.mimic_source >= 0) {
        v.source = model.joint(j.mimic_source).variable;
        v.multiplier = j.mimic_multiplier;
        v.offset = j.mimic_offset;
      }
      values.push_back(v);
    }
  }

  /// out = the parent's rotation (column-major 4x4 storage P) times column k of the origin's.
  static void column(const Step& st, int k, const double* P, double* out) {
    const double* p0 = P + 4 * st.row[k][0];
    const double v0 = st.value[k][0];
    switch (st.count[k]) {
      case 1:
        out[0] = v0 * p0[0];
        out[1] = v0 * p0[1];
        out[2] = v0 * p0[2];
        return;
      case 2: {
        const double* p1 = P + 4 * st.row[k][1];
        const double v1 = st.value[k][1];
        out[0] = v0 * p0[0] + v1 * p1[0];
        out[1] = v0 * p0[1] + v1 * p1[1];
        out[2] = v0 * p0[2] + v1 * p1[2];
        return;
      }
      case 3: {
        const double v1 = st.value[k][1], v2 = st.value[k][2];
        out[0] = v0 * P[0] + v1 * P[4] + v2 * P[8];
        out[1] = v0 * P[1] + v1 * P[5] + v2 * P[9];
        out[2] = v0 * P[2] + v1 * P[6] + v2 * P[10];
        return;
      }
      default:
        out[0] = out[1] = out[2] = 0.0;
    }
  }
};

std::size_t turningJoints(const FkProgram& program);

}  // namespace mbm::detail
