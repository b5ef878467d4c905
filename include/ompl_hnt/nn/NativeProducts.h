#pragma once

#include <cstddef>

namespace ompl_hnt::nn
{
    /** \brief C = op(A) op(B), or C += op(A) op(B) when \e accumulate, for column-major float matrices with
        leading dimensions (op transposes when asked); C is m x n, the inner dimension k, and C must not
        overlap A or B. The network's matrix products go through here: this one translation unit is
        compiled for the build machine's widest vectors (AVX2, AVX-512) with a private copy of Eigen, so
        the rest of the library, and every Eigen object that crosses its API, keeps the compiler's default
        Eigen ABI (that of users' programs, OMPL and MoveIt). Plain pointers are its whole interface. */
    void nativeProduct(bool transposeA, bool transposeB, std::ptrdiff_t m, std::ptrdiff_t n, std::ptrdiff_t k,
                       const float* A, std::ptrdiff_t lda, const float* B, std::ptrdiff_t ldb,
                       bool accumulate, float* C, std::ptrdiff_t ldc);

    /** \brief The instruction sets the product kernel was compiled for, e.g. "AVX-512" or "SSE2". */
    const char* nativeProductInstructionSet();
}  // namespace ompl_hnt::nn
