// The sphere kernel with AVX2: four states per run. This file alone is compiled with -mavx2
// (engine/CMakeLists.txt), without FMA so that products and sums round as in the scalar code;
// bestSphereKernel() calls it only on CPUs that have AVX2.
#if defined(__x86_64__) && defined(MBM_SPHERE_AVX2)
#ifndef __AVX2__
#error "sphere_kernel_avx2.cpp must be compiled with -mavx2"
#endif
#ifdef __FMA__
#error "sphere_kernel_avx2.cpp must be compiled without FMA (the same bits as the scalar code)"
#endif
#define MBM_SPHERE_NS avx2
#include "sphere_kernel_impl.h"

namespace mbm::detail {

namespace {
using Avx2 = avx2::Kernel<std::experimental::simd<double, std::experimental::simd_abi::_VecBuiltin<32>>>;
static_assert(Avx2::L == 4);
std::uint32_t runAvx2(const SphereProgram& p, const double* const* q, int count, const double* root, double* scratch,
                      bool stop_early, const std::uint32_t* settled, std::uint32_t* hits, std::uint32_t* proved,
                      std::uint32_t proof_stop, double margin) {
  return Avx2::run(p, q, count, root, scratch, stop_early, settled, hits, proved, proof_stop, margin);
}
}  // namespace

SphereKernelInfo sphereKernelAvx2() { return {&runAvx2, 4, "avx2"}; }

}  // namespace mbm::detail
#else
#include "sphere_kernel.h"
namespace mbm::detail {
SphereKernelInfo sphereKernelAvx2() { return sphereKernelSse2(); }
}  // namespace mbm::detail
#endif
