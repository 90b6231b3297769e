// The sphere kernel with SSE2 (two states per run; part of every x86-64) and the scalar kernel
// (one state per run), from the same code as the AVX2 kernel: the three give the same bits.
#define MBM_SPHERE_NS base
#include "sphere_kernel_impl.h"

#include <cstdlib>
#include <cstring>

namespace mbm::detail {

namespace {
namespace stdx = std::experimental;
using Scalar = base::Kernel<stdx::simd<double, stdx::simd_abi::scalar>>;
std::uint32_t runScalar(const SphereProgram& p, const double* const* q, int count, const double* root,
                        double* scratch, bool stop_early, const std::uint32_t* settled, std::uint32_t* hits, std::uint32_t* proved,
                      std::uint32_t proof_stop, double margin) {
  return Scalar::run(p, q, count, root, scratch, stop_early, settled, hits, proved, proof_stop, margin);
}
#ifdef __SSE2__
using Sse2 = base::Kernel<stdx::simd<double, stdx::simd_abi::_VecBuiltin<16>>>;
static_assert(Sse2::L == 2);
std::uint32_t runSse2(const SphereProgram& p, const double* const* q, int count, const double* root, double* scratch,
                      bool stop_early, const std::uint32_t* settled, std::uint32_t* hits, std::uint32_t* proved,
                      std::uint32_t proof_stop, double margin) {
  return Sse2::run(p, q, count, root, scratch, stop_early, settled, hits, proved, proof_stop, margin);
}
#endif
}  // namespace

SphereKernelInfo sphereKernelScalar() { return {&runScalar, 1, "scalar"}; }

SphereKernelInfo sphereKernelSse2() {
#ifdef __SSE2__
  return {&runSse2, 2, "sse2"};
#else
  return sphereKernelScalar();
#endif
}

SphereKernelInfo bestSphereKernel() {
  if (const char* e = std::getenv("MBM_SIMD")) {
    if (std::strcmp(e, "scalar") == 0) return sphereKernelScalar();
    if (std::strcmp(e, "sse2") == 0) return sphereKernelSse2();
  }
#if defined(__x86_64__) && defined(MBM_SPHERE_AVX2)
  if (__builtin_cpu_supports("avx2")) return sphereKernelAvx2();
#endif
  return sphereKernelSse2();
}

SphereKernelInfo bestBatchKernel() {
  const char* e = std::getenv("MBM_SIMD");
  if (e && std::strcmp(e, "avx2f") != 0) return bestSphereKernel();
#if defined(__x86_64__) && defined(MBM_SPHERE_AVX2)
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return sphereKernelAvx2Float();
#endif
  return bestSphereKernel();
}

}  // namespace mbm::detail
