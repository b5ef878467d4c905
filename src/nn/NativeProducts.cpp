// The one translation unit built for the build machine's CPU (see NativeProducts.h). Eigen is renamed here,
// so its templates instantiated with wide vectors (and their own aligned allocator for GEMM blocks) can
// never be merged with, or serve, the default-ABI instantiations of the rest of the library.
#include "ompl_hnt/nn/NativeProducts.h"

#define Eigen OmplHntNativeEigen
#include <Eigen/Core>

namespace ompl_hnt::nn
{
    namespace
    {
        using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;
        using ConstView = Eigen::Map<const Matrix, 0, Eigen::OuterStride<>>;
        using View = Eigen::Map<Matrix, 0, Eigen::OuterStride<>>;

        template <typename OpA, typename OpB>
        void multiply(const OpA& a, const OpB& b, bool accumulate, View& c)
        {
            if (accumulate)
                c.noalias() += a * b;
            else
                c.noalias() = a * b;
        }
    }  // namespace

    void nativeProduct(bool transposeA, bool transposeB, std::ptrdiff_t m, std::ptrdiff_t n, std::ptrdiff_t k,
                       const float* A, std::ptrdiff_t lda, const float* B, std::ptrdiff_t ldb,
                       bool accumulate, float* C, std::ptrdiff_t ldc)
    {
        View c(C, m, n, Eigen::OuterStride<>(ldc));
        const ConstView a(A, transposeA ? k : m, transposeA ? m : k, Eigen::OuterStride<>(lda));
        const ConstView b(B, transposeB ? n : k, transposeB ? k : n, Eigen::OuterStride<>(ldb));
        if (transposeA && transposeB)
            multiply(a.transpose(), b.transpose(), accumulate, c);
        else if (transposeA)
            multiply(a.transpose(), b, accumulate, c);
        else if (transposeB)
            multiply(a, b.transpose(), accumulate, c);
        else
            multiply(a, b, accumulate, c);
    }

    const char* nativeProductInstructionSet()
    {
#if defined(__AVX512F__)
        return "AVX-512";
#elif defined(__AVX2__) && defined(__FMA__)
        return "AVX2+FMA";
#elif defined(__AVX__)
        return "AVX";
#else
        return "SSE2";
#endif
    }
}  // namespace ompl_hnt::nn
