// Internal: the sphere kernel's code, included once per instruction set by
// sphere_kernel_<isa>.cpp with MBM_SPHERE_NS set to a namespace of that file's own (so that
// no function of the AVX2 file can stand in for another file's). Plain data and
// std::experimental::simd only: no Eigen, no standard containers.
//
// Kernel<V> runs in V's element type T. With double it has forwardKinematics' bits (margin 0).
// With float (twice the lanes per register) its poses and centres are off by rounding, which
// the caller's `margin` covers: every test that certifies a state free reaches that much
// farther, every proof of a collision needs that much more overlap, so a float verdict is
// never one the exact check would contradict; its poses are not forwardKinematics' and are
// not to be written to a state (SphereKernelInfo::exact_poses).
#pragma once

#include "sphere_kernel.h"

#include <bitset>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <experimental/simd>
#include <type_traits>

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
  using T = typename V::value_type;
  static constexpr bool kFloat = std::is_same_v<T, float>;

  static V load(const T* x) { return V(x, stdx::element_aligned); }
  static void store(T* x, const V& v) { v.copy_to(x, stdx::element_aligned); }
  // A constant of the program in the kernel's type (double kernels: the value itself).
  static V k(double x) { return V(static_cast<T>(x)); }

  // A mask as bits and back (libstdc++'s bitset extension of simd_mask: a movemask, not a loop
  // over the lanes).
  static std::uint32_t bits(const M& m) { return static_cast<std::uint32_t>(m.__to_bitset().to_ulong()); }
  static M maskOf(std::uint32_t b) { return M::__from_bitset(std::bitset<L>(b & ((1u << L) - 1u))); }

  static void sinCos(const V& x, V& s, V& c) {
    if constexpr (kFloat)
      sinCosFloat(x, s, c);
    else
      sinCosDouble(x, s, c);
  }

  // Float kernels: Cody-Waite reduction by pi/2 in three parts and Cephes' single-precision
  // polynomials (about 1e-7 absolute for |x| below 1e4; larger angles go to libm per lane).
  static void sinCosFloat(const V& x, V& s, V& c) {
    const V k = stdx::round(x * V(0.636619772367581343f));
    const V r = ((x - k * V(1.5703125f)) - k * V(4.837512969970703125e-4f)) - k * V(7.54978995489188216e-8f);
    const V z = r * r;
    const V sr = r + (r * z) * ((z * V(-1.9515295891e-4f) + V(8.3321608736e-3f)) * z + V(-1.6666654611e-1f));
    const V cr = (V(1.0f) - V(0.5f) * z) +
                 (z * z) * ((z * V(2.443315711809948e-5f) + V(-1.388731625493765e-3f)) * z + V(4.166664568298827e-2f));
    quadrant(k, sr, cr, s, c);
  }

  // Double kernels: sin and cos as forwardKinematics' sinCos (kinematics.cpp), the same
  // operations in the same order, so the same bits; the quadrant from the rounded multiple k of
  // pi/2 (exact on doubles).
  static void sinCosDouble(const V& x, V& s, V& c) {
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
    quadrant(k, sr, cr, s, c);
  }

  // sin and cos of x = r + n pi/2 from those of r (sr, cr): n mod 4 picks the quadrant.
  static void quadrant(const V& n, const V& sr, const V& cr, V& s, V& c) {
    const V m4 = n - k(4.0) * stdx::floor(n * k(0.25));  // n mod 4 in 0..3
    const M odd = (m4 == k(1.0)) || (m4 == k(3.0));
    s = sr;
    c = cr;
    stdx::where(odd, s) = cr;
    stdx::where(odd, c) = sr;
    stdx::where(m4 >= k(2.0), s) = -s;
    stdx::where((m4 == k(1.0)) || (m4 == k(2.0)), c) = -c;
  }

  // out (3 values) = the parent's rotation P (9 values, column-major) times column k of the
  // joint origin's rotation, over its non-zero entries in order (FkProgram::column).
  static void column(const FkProgram::Step& st, int col, const T* P, V* out) {
    const int n = st.count[col];
    if (n == 0) {
      out[0] = out[1] = out[2] = V(T(0));
      return;
    }
    for (int r = 0; r < 3; ++r) {
      V acc = times(st.value[col][0], P + (3 * st.row[col][0] + r) * L);
      for (int e = 1; e < n; ++e) acc = acc + times(st.value[col][e], P + (3 * st.row[col][e] + r) * L);
      out[r] = acc;
    }
  }

  // v times the values at x: a copy or a negation for v = 1 or -1 (the same bits as the
  // product, without the multiplication: URDF origins are mostly quarter turns).
  static V times(double v, const T* x) {
    if (v == 1.0) return load(x);
    if (v == -1.0) return -load(x);
    return k(v) * load(x);
  }

  static void forward(const SphereProgram& p, const double* const* q, const double* root, T* scratch) {
    T* jv = scratch;                  // per step: the joint's value
    T* sines = jv + p.nsteps * L;     // per turning joint
    T* cosines = sines + p.turning * L;
    T* poses = scratch + p.posesOffset() * L;
    for (int i = 0; i < p.nsteps; ++i) {
      if (p.steps[i].kind == FkProgram::kFixed) continue;  // no value read
      const FkProgram::Value& v = p.values[i];
      T* out = jv + i * L;
      // Float kernels: large angles brought into [-pi, pi] in double first (a float keeps 6e-8
      // of a value: of a continuous joint's 100 rad, 6e-6 rad), through libm's sine and cosine
      // of the angle itself, as forwardKinematics takes them.
      const bool reduce = kFloat && p.steps[i].kind != FkProgram::kPrismatic;
      auto value = [reduce](double x) {
        return static_cast<T>(reduce && std::abs(x) > 16.0 ? std::atan2(std::sin(x), std::cos(x)) : x);
      };
      if (v.source < 0 && v.variable >= 0) {  // most joints: the variable itself
        for (int j = 0; j < L; ++j) out[j] = static_cast<T>(q[j][v.variable]);
        if (reduce && stdx::any_of(stdx::abs(load(out)) > V(T(16))))
          for (int j = 0; j < L; ++j) out[j] = value(q[j][v.variable]);
        continue;
      }
      for (int j = 0; j < L; ++j)
        out[j] = value(v.source >= 0 ? v.multiplier * q[j][v.source] + v.offset : v.variable >= 0 ? q[j][v.variable] : 0.0);
    }
    for (int t = 0; t < p.turning; ++t) {
      const V x = k(p.sign[t]) * load(jv + p.revolute[t] * L);
      const M near = stdx::abs(x) < k(kFloat ? 1e4 : 1e5);
      V a(T(0));
      stdx::where(near, a) = x;
      V s, c;
      sinCos(a, s, c);
      store(sines + t * L, s);
      store(cosines + t * L, c);
      if (!stdx::all_of(near))  // angles the reduction does not cover, as forwardKinematics
        for (int j = 0; j < L; ++j)
          if (!near[j]) {
            const double xj = x[j];
            sines[t * L + j] = static_cast<T>(std::sin(xj));
            cosines[t * L + j] = static_cast<T>(std::cos(xj));
          }
    }
    for (int e = 0; e < 12; ++e) store(poses + e * L, k(root[e]));
    // Float kernels: the steps without the origins' entries that single precision cannot hold
    // beside the others (below 1e-10: the cosines of nearly quarter turns).
    const FkProgram::Step* steps = kFloat && p.fsteps ? p.fsteps : p.steps;
    for (int i = 0; i < p.nsteps; ++i) {
      const FkProgram::Step& st = steps[i];
      const T* P = poses + 12 * st.parent * L;
      T* C = poses + 12 * st.child * L;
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
            for (int e = 0; e < 12; ++e) parent[e] = P[e * L + j];
            p.off_axis(p.model, i, parent, jv[i * L + j], out);
            for (int e = 0; e < 9; ++e) C[e * L + j] = static_cast<T>(out[e]);
          }
          break;
        default:
          for (int e = 0; e < 3; ++e) {
            V col[3];
            column(st, e, P, col);
            for (int r = 0; r < 3; ++r) store(C + (3 * e + r) * L, col[r]);
          }
      }
      V t[3] = {load(P + 9 * L), load(P + 10 * L), load(P + 11 * L)};
      for (int e = 0; e < st.tcount; ++e) {
        const int row = st.trow[e];
        for (int r = 0; r < 3; ++r) t[r] = t[r] + times(st.tvalue[e], P + (3 * row + r) * L);
      }
      if (st.kind == FkProgram::kPrismatic) {
        const V qv = load(jv + i * L);
        for (int r = 0; r < 3; ++r)
          t[r] = t[r] + qv * ((load(P + r * L) * k(st.slide[0]) + load(P + (3 + r) * L) * k(st.slide[1])) +
                              load(P + (6 + r) * L) * k(st.slide[2]));
      }
      for (int r = 0; r < 3; ++r) store(C + (9 + r) * L, t[r]);
    }
  }

  // The program's data in the kernel's type: the double arrays, or their float copies.
  static const T* pick(const double* d, const float* f) {
    if constexpr (kFloat)
      return f;
    else
      return d;
  }
  static T pick(double d, float f) {
    if constexpr (kFloat)
      return f;
    else
      return d;
  }

  // A point of the link frame (s[0], s[1], s[2]) in the world, at pose `P` (12 values).
  static void place(const T* P, const T* s, V* out) {
    for (int r = 0; r < 3; ++r)
      out[r] = ((load(P + r * L) * V(s[0]) + load(P + (3 + r) * L) * V(s[1])) + load(P + (6 + r) * L) * V(s[2])) +
               load(P + (9 + r) * L);
  }

  // Lanes where a sphere at c (world) of radius `reach` (its radius plus the padding) reaches
  // the obstacle.
  static M reaches(const SphereObstacle& o, const V* c, double reach) {
    const T* oc = pick(o.c, o.fc);
    const T* rows = pick(o.rows, o.frows);
    const V dx = c[0] - V(oc[0]), dy = c[1] - V(oc[1]), dz = c[2] - V(oc[2]);
    switch (o.kind) {
      case SphereObstacle::kSphere: {
        const double R = reach + o.radius;
        return dx * dx + dy * dy + dz * dz <= k(R * R);
      }
      case SphereObstacle::kHalfSpace:
        return dx * V(rows[0]) + dy * V(rows[1]) + dz * V(rows[2]) <= k(reach);
      case SphereObstacle::kCapsule: {
        V t = dx * V(rows[0]) + dy * V(rows[1]) + dz * V(rows[2]);
        t = stdx::clamp(t, V(-pick(o.half_length, o.fhalf_length)), V(pick(o.half_length, o.fhalf_length)));
        const V ex = dx - t * V(rows[0]), ey = dy - t * V(rows[1]), ez = dz - t * V(rows[2]);
        const double R = reach + o.radius;
        return ex * ex + ey * ey + ez * ez <= k(R * R);
      }
      case SphereObstacle::kBox: {
        V d2(T(0));
        for (int a = 0; a < 3; ++a) {
          const V l = dx * V(rows[3 * a]) + dy * V(rows[3 * a + 1]) + dz * V(rows[3 * a + 2]);
          const V e = stdx::max(stdx::abs(l) - V(pick(o.half, o.fhalf)[a]), V(T(0)));
          d2 = d2 + e * e;
        }
        return d2 <= k(reach * reach);
      }
      case SphereObstacle::kCylinder: {
        const V lx = dx * V(rows[0]) + dy * V(rows[1]) + dz * V(rows[2]);
        const V ly = dx * V(rows[3]) + dy * V(rows[4]) + dz * V(rows[5]);
        const V lz = dx * V(rows[6]) + dy * V(rows[7]) + dz * V(rows[8]);
        const V er = stdx::max(stdx::sqrt(lx * lx + ly * ly) - V(pick(o.radius, o.fradius)), V(T(0)));
        const V ez = stdx::max(stdx::abs(lz) - V(pick(o.half_length, o.fhalf_length)), V(T(0)));
        return er * er + ez * ez <= k(reach * reach);
      }
    }
    return M(true);
  }

  // Lanes where a sphere at c of radius `reach` reaches a world axis-aligned box (centre bc,
  // half extents bh): the cheap first test.
  static M reachesBox(const T* bc, const T* bh, const V* c, double reach) {
    V d2(T(0));
    for (int a = 0; a < 3; ++a) {
      const V e = stdx::max(stdx::abs(c[a] - V(bc[a])) - V(bh[a]), V(T(0)));
      d2 = d2 + e * e;
    }
    return d2 <= k(reach * reach);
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

  static std::uint32_t run(const SphereProgram& p, const double* const* q, int count, const double* root,
                           double* raw_scratch, bool stop_early, const std::uint32_t* settled, std::uint32_t* hits,
                           std::uint32_t* proved, std::uint32_t proof_stop, double margin) {
    // Float kernels keep their values in the first half of the (double) scratch.
    T* scratch = reinterpret_cast<T*>(raw_scratch);
    const double* lanes[L];
    for (int j = 0; j < L; ++j) lanes[j] = q[j < count ? j : count - 1];
    forward(p, lanes, root, scratch);
    const T* poses = scratch + p.posesOffset() * L;
    T* centres = scratch + p.centresOffset() * L;
    // Every test that certifies reaches `margin` farther (sphere radii and padding), every
    // proof needs `margin` more overlap (double kernels: margin 0, the same bits as without).
    const double pad = p.pad + margin, proof_pad = p.pad - p.proof_slack - margin;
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
    T* body_centres = scratch + p.bodyCentresOffset() * L;
    const bool lazy = p.lazy_centres && p.nbodies <= kLazyBodies;
    bool placed[kLazyBodies];
    auto placeSpheres = [&](int b) {
      if (lazy) {
        if (placed[b]) return;
        placed[b] = true;
      }
      const T* P = poses + 12 * p.body_link[b] * L;
      for (int i = p.body_first[b], e = i + p.body_count[b]; i < e; ++i) {
        V c[3];
        place(P, pick(p.sphere, p.fsphere) + 4 * i, c);
        for (int k = 0; k < 3; ++k) store(centres + (3 * i + k) * L, c[k]);
      }
    };
    for (int b = 0; b < p.nbodies; ++b) {
      const T* P = poses + 12 * p.body_link[b] * L;
      if (lazy)
        placed[b] = false;
      else
        placeSpheres(b);
      V c[3];
      place(P, pick(p.body_sphere, p.fbody_sphere) + 4 * b, c);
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
      return dx * dx + dy * dy + dz * dz <= k(R * R);
    };
    std::uint32_t proofs = 0;  // lanes proved colliding so far
    if (proved) *proved = 0;
    // Proofs: the lanes of `lanes` where a core sphere of body a comes within the padding (less
    // the slack) of a core sphere of body b (proveSelf), or of body b of obstacle o (proveWorld).
    auto core = [&](int i, int b, V* c) {
      place(poses + 12 * p.body_link[b] * L, pick(p.core, p.fcore) + 4 * i, c);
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
          const double R = p.core[4 * i + 3] + p.core[4 * (p.core_first[b] + j) + 3] + proof_pad;
          if (R > 0.0) out = out || (within(ci, cb[j], R) && lanes);
        }
        if (stdx::any_of(out)) return out;
      }
      return out;
    };
    auto proveWorld = [&](int b, const SphereObstacle& o, const M& lanes) {
      M out(false);
      for (int i = p.core_first[b], ie = i + p.core_count[b]; i < ie; ++i) {
        const double R = p.core[4 * i + 3] + proof_pad;
        if (R <= 0.0) continue;
        V ci[3];
        core(i, b, ci);
        out = out || (reaches(o, ci, R) && lanes);
        if (stdx::any_of(out)) return out;
      }
      return out;
    };
    // Self pairs first: more random states collide with the robot itself than with the world.
    // Their bounding spheres are tested a chunk of pairs at a time without a branch, then only
    // the pairs some lane reaches are followed (most pairs of a free state are far apart).
    constexpr int kChunk = 64;
    std::uint32_t reach_bits[kChunk];
    for (int k0 = 0; k0 < p.npairs; k0 += kChunk) {
      const int k1 = k0 + kChunk < p.npairs ? k0 + kChunk : p.npairs;
      const std::uint32_t open_bits = bits(open());
      std::uint32_t any = 0;
      for (int k = k0; k < k1; ++k) {
        const int a = p.pair_a[k], b = p.pair_b[k];
        V ca[3], cb[3];
        bodyCentre(a, ca);
        bodyCentre(b, cb);
        std::uint32_t r = bits(within(ca, cb, p.body_sphere[4 * a + 3] + p.body_sphere[4 * b + 3] + pad)) & open_bits;
        if (settled) r &= ~(settled[a] & settled[b]);
        reach_bits[k - k0] = r;
        any |= r;
      }
      if (!any) continue;
      for (int k = k0; k < k1; ++k) {
        if (!reach_bits[k - k0]) continue;
        const int a = p.pair_a[k], b = p.pair_b[k];
        V cb[3];
        bodyCentre(b, cb);
        const double rb = p.body_sphere[4 * b + 3];
        // Lanes whose pair is within reach (and still open) and not cleared by its table.
        M live = maskOf(reach_bits[k - k0]) && open();
        if (stdx::none_of(live)) continue;
        if (const SphereTable* t = p.pair_table[k]) {
          const std::uint32_t was = bits(live);
          std::uint32_t left = was;
          for (std::uint32_t r = was; r; r &= r - 1) {
            const int j = __builtin_ctz(r);
            if (clears(*t, lanes[j])) left &= ~(1u << j);
          }
          if (!left) continue;
          if (left != was) live = maskOf(left);
        }
        M hit(false);
        placeSpheres(a);
        placeSpheres(b);
        for (int i = p.body_first[a], ie = i + p.body_count[a]; i < ie; ++i) {
          V si[3];
          centre(i, si);
          const double ri = p.sphere[4 * i + 3] + pad;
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
    }
    for (int b = 0; b < p.nbodies; ++b) {
      const int nb = p.node_first[b], ne = p.node_last[b];
      if (nb == ne) continue;
      const M moved = (settled ? !maskOf(settled[b]) : M(true)) && open();
      if (stdx::none_of(moved)) continue;
      V cb[3];
      bodyCentre(b, cb);
      const double breach = p.body_sphere[4 * b + 3] + pad;
      // The obstacle of a leaf, for the lanes `live` that reach its box: false when the kernel
      // is done (a proof in proof_stop, or no lane left to certify).
      auto obstacle = [&](const SphereNode& nd, M live) __attribute__((always_inline)) {
        const SphereObstacle& o = p.obstacles[nd.obstacle];
        live = live && reaches(o, cb, breach);
        if (stdx::none_of(live)) return true;
        M hit(false);
        placeSpheres(b);
        for (int i = p.body_first[b], ie = i + p.body_count[b]; i < ie; ++i) {
          V c[3];
          centre(i, c);
          hit = hit || (reaches(o, c, p.sphere[4 * i + 3] + pad) && live);
        }
        bad = bad || hit;
        if (hits) hits[p.npairs + b] |= bits(hit);
        if (proved && o.exact && p.core_count[b]) {
          const M open_hit = hit && !maskOf(proofs);
          if (stdx::any_of(open_hit)) {
            proofs |= bits(proveWorld(b, o, open_hit));
            *proved = proofs;
            if (proofs & proof_stop) return false;
          }
        }
        return !(stop_early && !hits && stdx::all_of(bad));
      };
      for (int n = nb; n < ne;) {
        const SphereNode& nd = p.nodes[n];
        if (nd.bounded && nd.obstacle >= 0) {
          // A run of bounded leaves (a flat tree's children): their boxes tested without a
          // branch, then only the obstacles some lane reaches.
          constexpr int kRun = 32;
          std::uint32_t reach_bits[kRun];
          const std::uint32_t live_bits = bits(moved && open());
          std::uint32_t any = 0;
          int e = n;
          for (; e < ne && e - n < kRun && p.nodes[e].bounded && p.nodes[e].obstacle >= 0; ++e) {
            const SphereNode& leaf = p.nodes[e];
            const std::uint32_t r = bits(reachesBox(pick(leaf.c, leaf.fc), pick(leaf.half, leaf.fhalf), cb, breach)) & live_bits;
            reach_bits[e - n] = r;
            any |= r;
          }
          if (any)
            for (int i = n; i < e; ++i)
              if (reach_bits[i - n] && !obstacle(p.nodes[i], maskOf(reach_bits[i - n]) && open())) return 0;
          n = e;
          continue;
        }
        M live = moved && open();
        if (nd.bounded) {
          live = live && reachesBox(pick(nd.c, nd.fc), pick(nd.half, nd.fhalf), cb, breach);
          if (stdx::none_of(live)) {
            n = nd.skip;
            continue;
          }
        }
        ++n;
        if (nd.obstacle < 0) continue;  // an inner node: its children next
        if (!obstacle(nd, live)) return 0;
      }
    }
    return bits(!bad);
  }
};

}  // namespace mbm::detail::MBM_SPHERE_NS
