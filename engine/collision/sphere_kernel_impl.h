// Internal: the sphere kernel's code, included once per instruction set by
// sphere_kernel_<isa>.cpp with MBM_SPHERE_NS set to a namespace of that file's own (so that
// no function of the AVX2 file can stand in for another file's). Plain data and
// std::experimental::simd only: no Eigen, no standard containers.
#pragma once

#include "sphere_kernel.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <experimental/simd>

#ifndef MBM_SPHERE_NS
#error "define MBM_SPHERE_NS before including sphere_kernel_impl.h"
#endif

namespace mbm::detail::MBM_SPHERE_NS {

namespace stdx = std::experimental;

// Bodies whose sphere centres a kernel places only when a test needs them (more: all at once).
inline constexpr int kLazyBodies = 128;

template <class V>
struct Kernel {
  static constexpr int L = static_cast<int>(V::size());
  using M = typename V::mask_type;

  static V load(const double* x) { return V(x, stdx::element_aligned); }
  static void store(double* x, const V& v) { v.copy_to(x, stdx::element_aligned); }

  static std::uint32_t bits(const M& m) {
    std::uint32_t b = 0;
    for (int j = 0; j < L; ++j)
      if (m[j]) b |= 1u << j;
    return b;
  }

  // sin and cos as forwardKinematics' sinCos (kinematics.cpp): the same operations in the same
  // order, so the same bits; the quadrant from the rounded multiple k of pi/2 (exact on doubles).
  static void sinCos(const V& x, V& s, V& c) {
    V half(0.5);
    stdx::where(x < 0.0, half) = V(-0.5);  // copysign(0.5, x); -0.0 rounds to 0 either way
    const V k = stdx::trunc(x * V(6.36619772367581382433e-01) + half);
    const V r = (x - k * V(1.57079632673412561417e+00)) - k * V(6.07710050650619224932e-11);
    const V z = r * r;
    V ps = z * V(1.58969099521155010221e-10) + V(-2.50507602534068634195e-08);
    ps = z * ps + V(2.75573137070700676789e-06);
    ps = z * ps + V(-1.98412698298579493134e-04);
    ps = z * ps + V(8.33333333332248946124e-03);
    ps = z * ps + V(-1.66666666666666324348e-01);
    const V sr = r + (r * z) * ps;
    const V hz = V(0.5) * z, w = V(1.0) - hz;
    V pc = z * V(-1.13596475577881948265e-11) + V(2.08757232129817482790e-09);
    pc = z * pc + V(-2.75573143513906633035e-07);
    pc = z * pc + V(2.48015872894767294178e-05);
    pc = z * pc + V(-1.38888888888741095749e-03);
    pc = z * pc + V(4.16666666666666019037e-02);
    const V cr = w + (((V(1.0) - w) - hz) + (z * z) * pc);
    const V m4 = k - V(4.0) * stdx::floor(k * V(0.25));  // n mod 4 in 0..3
    const M odd = (m4 == V(1.0)) || (m4 == V(3.0));
    s = sr;
    c = cr;
    stdx::where(odd, s) = cr;
    stdx::where(odd, c) = sr;
    stdx::where(m4 >= V(2.0), s) = -s;
    stdx::where((m4 == V(1.0)) || (m4 == V(2.0)), c) = -c;
  }

  // out (3 values) = the parent's rotation P (9 values, column-major) times column k of the
  // joint origin's rotation, over its non-zero entries in order (FkProgram::column).
  static void column(const FkProgram::Step& st, int k, const double* P, V* out) {
    const int n = st.count[k];
    if (n == 0) {
      out[0] = out[1] = out[2] = V(0.0);
      return;
    }
    for (int r = 0; r < 3; ++r) {
      V acc = V(st.value[k][0]) * load(P + (3 * st.row[k][0] + r) * L);
      for (int e = 1; e < n; ++e) acc = acc + V(st.value[k][e]) * load(P + (3 * st.row[k][e] + r) * L);
      out[r] = acc;
    }
  }

  static void forward(const SphereProgram& p, const double* const* q, const double* root, double* scratch) {
    double* jv = scratch;                  // per step: the joint's value
    double* sines = jv + p.nsteps * L;     // per turning joint
    double* cosines = sines + p.turning * L;
    double* poses = scratch + p.posesOffset() * L;
    for (int i = 0; i < p.nsteps; ++i) {
      const FkProgram::Value& v = p.values[i];
      double* out = jv + i * L;
      for (int j = 0; j < L; ++j) {
        double x = 0.0;
        if (v.source >= 0)
          x = v.multiplier * q[j][v.source] + v.offset;
        else if (v.variable >= 0)
          x = q[j][v.variable];
        out[j] = x;
      }
    }
    for (int t = 0; t < p.turning; ++t) {
      const V x = V(p.sign[t]) * load(jv + p.revolute[t] * L);
      const M near = stdx::abs(x) < V(1e5);
      V a(0.0);
      stdx::where(near, a) = x;
      V s, c;
      sinCos(a, s, c);
      store(sines + t * L, s);
      store(cosines + t * L, c);
      if (!stdx::all_of(near))  // angles the reduction does not cover, as forwardKinematics
        for (int j = 0; j < L; ++j)
          if (!near[j]) {
            const double xj = x[j];
            sines[t * L + j] = std::sin(xj);
            cosines[t * L + j] = std::cos(xj);
          }
    }
    for (int k = 0; k < 12; ++k) store(poses + k * L, V(root[k]));
    for (int i = 0; i < p.nsteps; ++i) {
      const FkProgram::Step& st = p.steps[i];
      const double* P = poses + 12 * st.parent * L;
      double* C = poses + 12 * st.child * L;
      switch (st.kind) {
        case FkProgram::kFrameAxis: {
          const V s = load(sines + st.turn * L), c = load(cosines + st.turn * L);
          V a[3], u[3], w[3];
          column(st, st.a, P, a);
          column(st, st.b, P, u);
          column(st, st.d, P, w);
          for (int r = 0; r < 3; ++r) {
            store(C + (3 * st.a + r) * L, a[r]);
            store(C + (3 * st.b + r) * L, c * u[r] + s * w[r]);
            store(C + (3 * st.d + r) * L, c * w[r] - s * u[r]);
          }
          break;
        }
        case FkProgram::kOffAxis:
          for (int j = 0; j < L; ++j) {
            double parent[12], out[9];
            for (int k = 0; k < 12; ++k) parent[k] = P[k * L + j];
            p.off_axis(p.model, i, parent, jv[i * L + j], out);
            for (int k = 0; k < 9; ++k) C[k * L + j] = out[k];
          }
          break;
        default:
          for (int k = 0; k < 3; ++k) {
            V col[3];
            column(st, k, P, col);
            for (int r = 0; r < 3; ++r) store(C + (3 * k + r) * L, col[r]);
          }
      }
      V t[3] = {load(P + 9 * L), load(P + 10 * L), load(P + 11 * L)};
      for (int e = 0; e < st.tcount; ++e) {
        const V v(st.tvalue[e]);
        const int row = st.trow[e];
        for (int r = 0; r < 3; ++r) t[r] = t[r] + v * load(P + (3 * row + r) * L);
      }
      if (st.kind == FkProgram::kPrismatic) {
        const V qv = load(jv + i * L);
        for (int r = 0; r < 3; ++r)
          t[r] = t[r] + qv * ((load(P + r * L) * V(st.slide[0]) + load(P + (3 + r) * L) * V(st.slide[1])) +
                              load(P + (6 + r) * L) * V(st.slide[2]));
      }
      for (int r = 0; r < 3; ++r) store(C + (9 + r) * L, t[r]);
    }
  }

  // A point of the link frame (x, y, z) in the world, at pose `P` (12 values).
  static void place(const double* P, double x, double y, double z, V* out) {
    for (int r = 0; r < 3; ++r)
      out[r] = ((load(P + r * L) * V(x) + load(P + (3 + r) * L) * V(y)) + load(P + (6 + r) * L) * V(z)) +
               load(P + (9 + r) * L);
  }

  // Lanes where a sphere at c (world) of radius `reach` (its radius plus the padding) reaches
  // the obstacle.
  static M reaches(const SphereObstacle& o, const V* c, double reach) {
    const V dx = c[0] - V(o.c[0]), dy = c[1] - V(o.c[1]), dz = c[2] - V(o.c[2]);
    switch (o.kind) {
      case SphereObstacle::kSphere: {
        const double R = reach + o.radius;
        return dx * dx + dy * dy + dz * dz <= V(R * R);
      }
      case SphereObstacle::kHalfSpace:
        return dx * V(o.rows[0]) + dy * V(o.rows[1]) + dz * V(o.rows[2]) <= V(reach);
      case SphereObstacle::kCapsule: {
        V t = dx * V(o.rows[0]) + dy * V(o.rows[1]) + dz * V(o.rows[2]);
        t = stdx::clamp(t, V(-o.half_length), V(o.half_length));
        const V ex = dx - t * V(o.rows[0]), ey = dy - t * V(o.rows[1]), ez = dz - t * V(o.rows[2]);
        const double R = reach + o.radius;
        return ex * ex + ey * ey + ez * ez <= V(R * R);
      }
      case SphereObstacle::kBox: {
        V d2(0.0);
        for (int k = 0; k < 3; ++k) {
          const V l = dx * V(o.rows[3 * k]) + dy * V(o.rows[3 * k + 1]) + dz * V(o.rows[3 * k + 2]);
          const V e = stdx::max(stdx::abs(l) - V(o.half[k]), V(0.0));
          d2 = d2 + e * e;
        }
        return d2 <= V(reach * reach);
      }
      case SphereObstacle::kCylinder: {
        const V lx = dx * V(o.rows[0]) + dy * V(o.rows[1]) + dz * V(o.rows[2]);
        const V ly = dx * V(o.rows[3]) + dy * V(o.rows[4]) + dz * V(o.rows[5]);
        const V lz = dx * V(o.rows[6]) + dy * V(o.rows[7]) + dz * V(o.rows[8]);
        const V er = stdx::max(stdx::sqrt(lx * lx + ly * ly) - V(o.radius), V(0.0));
        const V ez = stdx::max(stdx::abs(lz) - V(o.half_length), V(0.0));
        return er * er + ez * ez <= V(reach * reach);
      }
    }
    return M(true);
  }

  // Lanes where a sphere at c of radius `reach` reaches a world axis-aligned box (centre bc,
  // half extents bh): the cheap first test.
  static M reachesBox(const double* bc, const double* bh, const V* c, double reach) {
    V d2(0.0);
    for (int k = 0; k < 3; ++k) {
      const V e = stdx::max(stdx::abs(c[k] - V(bc[k])) - V(bh[k]), V(0.0));
      d2 = d2 + e * e;
    }
    return d2 <= V(reach * reach);
  }

  // Whether the table clears the pair at positions q (SelfTable::cell, then its bit).
  static bool clears(const SphereTable& t, const double* q) {
    int c = 0;
    for (int i = 0; i < t.naxes; ++i) {
      double v = q[t.variable[i]];
      if (t.wraps[i]) v = t.wrap(v);
      const double x = (v - t.lo[i]) * t.inv_width[i];
      if (!(x >= 0.0) || x >= t.cells[i]) return false;
      c += static_cast<int>(x) * t.stride[i];
    }
    return (t.safe[c >> 6] >> (c & 63)) & 1u;
  }

  static M maskOf(std::uint32_t b) {
    M m(false);
    for (int j = 0; j < L; ++j) m[j] = (b >> j) & 1u;
    return m;
  }

  static std::uint32_t run(const SphereProgram& p, const double* const* q, int count, const double* root,
                           double* scratch, bool stop_early, const std::uint32_t* settled, std::uint32_t* hits,
                           std::uint32_t* proved, std::uint32_t proof_stop) {
    const double* lanes[L];
    for (int j = 0; j < L; ++j) lanes[j] = q[j < count ? j : count - 1];
    forward(p, lanes, root, scratch);
    const double* poses = scratch + p.posesOffset() * L;
    double* centres = scratch + p.centresOffset() * L;
    M bad(false);
    for (int j = count; j < L; ++j) bad[j] = true;
    // With `hits`, every pair is followed for every lane (the exact check then takes only the
    // pairs some sphere reaches); without, lanes already uncertified are left alone.
    const M padding_lanes = bad;
    auto open = [&]() { return hits ? !padding_lanes : !bad; };
    if (hits)
      std::memset(hits, 0, sizeof(std::uint32_t) * static_cast<std::size_t>(p.npairs + p.nbodies));
    // Each body's bounding-sphere centre in the world; its spheres' centres when a test needs
    // them (all of them for callers that read them: lazy_centres off).
    double* body_centres = scratch + p.bodyCentresOffset() * L;
    const bool lazy = p.lazy_centres && p.nbodies <= kLazyBodies;
    bool placed[kLazyBodies];
    auto placeSpheres = [&](int b) {
      if (lazy) {
        if (placed[b]) return;
        placed[b] = true;
      }
      const double* P = poses + 12 * p.body_link[b] * L;
      for (int i = p.body_first[b], e = i + p.body_count[b]; i < e; ++i) {
        V c[3];
        const double* s = p.sphere + 4 * i;
        place(P, s[0], s[1], s[2], c);
        for (int k = 0; k < 3; ++k) store(centres + (3 * i + k) * L, c[k]);
      }
    };
    for (int b = 0; b < p.nbodies; ++b) {
      const double* P = poses + 12 * p.body_link[b] * L;
      if (lazy)
        placed[b] = false;
      else
        placeSpheres(b);
      V c[3];
      const double* bs = p.body_sphere + 4 * b;
      place(P, bs[0], bs[1], bs[2], c);
      for (int k = 0; k < 3; ++k) store(body_centres + (3 * b + k) * L, c[k]);
    }
    auto centre = [&](int i, V* c) {
      for (int k = 0; k < 3; ++k) c[k] = load(centres + (3 * i + k) * L);
    };
    auto bodyCentre = [&](int b, V* c) {
      for (int k = 0; k < 3; ++k) c[k] = load(body_centres + (3 * b + k) * L);
    };
    auto within = [](const V* a, const V* b, double R) {
      const V dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
      return dx * dx + dy * dy + dz * dz <= V(R * R);
    };
    std::uint32_t proofs = 0;  // lanes proved colliding so far
    if (proved) *proved = 0;
    // Proofs: the lanes of `lanes` where a core sphere of body a comes within the padding (less
    // the slack) of a core sphere of body b (proveSelf), or of body b of obstacle o (proveWorld).
    auto core = [&](int i, int b, V* c) {
      const double* s = p.core + 4 * i;
      place(poses + 12 * p.body_link[b] * L, s[0], s[1], s[2], c);
    };
    auto proveSelf = [&](int a, int b, const M& lanes) {
      M out(false);
      V cb[kMaxCoreSpheres][3];  // b's core centres, placed once (the layer keeps at most these)
      const int nb = p.core_count[b];
      for (int j = 0; j < nb; ++j) core(p.core_first[b] + j, b, cb[j]);
      for (int i = p.core_first[a], ie = i + p.core_count[a]; i < ie; ++i) {
        V ci[3];
        core(i, a, ci);
        for (int j = 0; j < nb; ++j) {
          const double R = p.core[4 * i + 3] + p.core[4 * (p.core_first[b] + j) + 3] + p.pad - p.proof_slack;
          if (R > 0.0) out = out || (within(ci, cb[j], R) && lanes);
        }
        if (stdx::any_of(out)) return out;
      }
      return out;
    };
    auto proveWorld = [&](int b, const SphereObstacle& o, const M& lanes) {
      M out(false);
      for (int i = p.core_first[b], ie = i + p.core_count[b]; i < ie; ++i) {
        const double R = p.core[4 * i + 3] + p.pad - p.proof_slack;
        if (R <= 0.0) continue;
        V ci[3];
        core(i, b, ci);
        out = out || (reaches(o, ci, R) && lanes);
        if (stdx::any_of(out)) return out;
      }
      return out;
    };
    // Self pairs first: more random states collide with the robot itself than with the world.
    for (int k = 0; k < p.npairs; ++k) {
      const int a = p.pair_a[k], b = p.pair_b[k];
      V ca[3], cb[3];
      bodyCentre(a, ca);
      bodyCentre(b, cb);
      const double ra = p.body_sphere[4 * a + 3], rb = p.body_sphere[4 * b + 3];
      // Lanes whose pair is within reach and not cleared by its table.
      M live = within(ca, cb, ra + rb + p.pad) && open();
      if (settled && (settled[a] & settled[b])) live = live && !maskOf(settled[a] & settled[b]);
      if (stdx::none_of(live)) continue;
      if (const SphereTable* t = p.pair_table[k]) {
        for (int j = 0; j < L; ++j)
          if (live[j] && clears(*t, lanes[j])) live[j] = false;
        if (stdx::none_of(live)) continue;
      }
      M hit(false);
      placeSpheres(a);
      placeSpheres(b);
      for (int i = p.body_first[a], ie = i + p.body_count[a]; i < ie; ++i) {
        V si[3];
        centre(i, si);
        const double ri = p.sphere[4 * i + 3] + p.pad;
        // Sphere i against b's bounding sphere, then against b's spheres.
        const M near = within(si, cb, ri + rb) && live;
        if (stdx::none_of(near)) continue;
        for (int j = p.body_first[b], je = j + p.body_count[b]; j < je; ++j) {
          V sj[3];
          centre(j, sj);
          hit = hit || (within(si, sj, ri + p.sphere[4 * j + 3]) && near);
        }
      }
      bad = bad || hit;
      if (hits) hits[k] = bits(hit);
      if (proved && p.core_count[a] && p.core_count[b]) {
        const M open_hit = hit && !maskOf(proofs);
        if (stdx::any_of(open_hit)) {
          proofs |= bits(proveSelf(a, b, open_hit));
          *proved = proofs;
          if (proofs & proof_stop) return 0;
        }
      }
      if (stop_early && !hits && stdx::all_of(bad)) return 0;
    }
    for (int b = 0; b < p.nbodies; ++b) {
      const int nb = p.node_first[b], ne = p.node_last[b];
      if (nb == ne) continue;
      const M moved = (settled ? !maskOf(settled[b]) : M(true)) && open();
      if (stdx::none_of(moved)) continue;
      V cb[3];
      bodyCentre(b, cb);
      const double breach = p.body_sphere[4 * b + 3] + p.pad;
      for (int n = nb; n < ne;) {
        const SphereNode& nd = p.nodes[n];
        M live = moved && open();
        if (nd.bounded) {
          live = live && reachesBox(nd.c, nd.half, cb, breach);
          if (stdx::none_of(live)) {
            n = nd.skip;
            continue;
          }
        }
        ++n;
        if (nd.obstacle < 0) continue;  // an inner node: its children next
        const SphereObstacle& o = p.obstacles[nd.obstacle];
        live = live && reaches(o, cb, breach);
        if (stdx::none_of(live)) continue;
        M hit(false);
        placeSpheres(b);
        for (int i = p.body_first[b], ie = i + p.body_count[b]; i < ie; ++i) {
          V c[3];
          centre(i, c);
          hit = hit || (reaches(o, c, p.sphere[4 * i + 3] + p.pad) && live);
        }
        bad = bad || hit;
        if (hits) hits[p.npairs + b] |= bits(hit);
        if (proved && o.exact && p.core_count[b]) {
          const M open_hit = hit && !maskOf(proofs);
          if (stdx::any_of(open_hit)) {
            proofs |= bits(proveWorld(b, o, open_hit));
            *proved = proofs;
            if (proofs & proof_stop) return 0;
          }
        }
        if (stop_early && !hits && stdx::all_of(bad)) return 0;
      }
    }
    return bits(!bad);
  }
};

}  // namespace mbm::detail::MBM_SPHERE_NS
