// The sphere kernel in single precision with AVX2: eight states per run, twice the double
// kernel's lanes per register. This file alone is compiled with -mavx2 -mfma
// (engine/CMakeLists.txt); bestBatchKernel() calls it only on CPUs that have both. Its poses
// are near forwardKinematics' only: the layer gives it a rounding margin and computes the
// double poses itself where the exact check needs them (sphere_layer.h).
#if defined(__x86_64__) && defined(MBM_SPHERE_AVX2)
#if !defined(__AVX2__) || !defined(__FMA__)
#error "sphere_kernel_avx2f.cpp must be compiled with -mavx2 -mfma"
#endif
#define MBM_SPHERE_NS avx2f
#include "sphere_kernel_impl.h"

namespace mbm::detail {

namespace {
using Avx2Float = avx2f::Kernel<std::experimental::simd<float, std::experimental::simd_abi::_VecBuiltin<32>>>;
static_assert(Avx2Float::L == 8);
std::uint32_t runAvx2Float(const SphereProgram& p, const double* const* q, int count, const double* root,
                           double* scratch, bool stop_early, const std::uint32_t* settled, std::uint32_t* hits,
                           std::uint32_t* proved, std::uint32_t proof_stop, double margin) {
  return Avx2Float::run(p, q, count, root, scratch, stop_early, settled, hits, proved, proof_stop, margin);
}
}  // namespace

SphereKernelInfo sphereKernelAvx2Float() { return {&runAvx2Float, 8, "avx2-float", false}; }

}  // namespace mbm::detail
#else
#include "sphere_kernel.h"
namespace mbm::detail {
SphereKernelInfo sphereKernelAvx2Float() { return bestSphereKernel(); }
}  // namespace mbm::detail
#endif
