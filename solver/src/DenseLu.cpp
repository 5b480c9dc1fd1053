#include "singularis/solver/DenseLu.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace singularis::solver
{
    namespace
    {
        constexpr double kPivotThreshold = 0.1;

/* The two loops that take the time are compiled twice, for AVX2 and for baseline x86-64, and the
   loader picks the one the CPU runs (GCC's target_clones). AVX2 without FMA rounds every product
   and sum as SSE2 does, so both give the same factors to the bit. */
#if defined(__GNUC__) && defined(__x86_64__)
#define SINGULARIS_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define SINGULARIS_VECTOR_CLONES
#endif

        /** PA = LU in place, column-major n × n; returns the sign of P. */
        SINGULARIS_VECTOR_CLONES int factorise(double *m, int n, int *swaps, int *rowCount)
        {
            int sign = 1;
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i)
                    rowCount[i] += m[static_cast<std::ptrdiff_t>(j) * n + i] != 0.0;
            for (int k = 0; k < n; ++k)
            {
                double *column = m + static_cast<std::ptrdiff_t>(k) * n;
                double largest = 0.0;
                for (int i = k; i < n; ++i)
                    largest = std::max(largest, std::abs(column[i]));
                // Threshold pivoting: of the rows within kPivotThreshold of the largest entry, the
                // sparsest one (in the input), so that dense rows are eliminated last, with less fill.
                int pivot = k;
                if (largest > 0.0)
                {
                    pivot = -1;
                    for (int i = k; i < n; ++i)
                        if (std::abs(column[i]) >= kPivotThreshold * largest && (pivot < 0 || rowCount[i] < rowCount[pivot]))
                            pivot = i;
                }
                swaps[k] = pivot;
                if (pivot != k)
                {
                    sign = -sign;
                    std::swap(rowCount[k], rowCount[pivot]);
                    for (int j = 0; j < n; ++j)
                        std::swap(m[static_cast<std::ptrdiff_t>(j) * n + k], m[static_cast<std::ptrdiff_t>(j) * n + pivot]);
                }
                if (largest == 0.0)
                    continue;
                const double p = column[k];
                for (int i = k + 1; i < n; ++i)
                    column[i] /= p;
                // Rank-one update of the trailing block, column by column, skipping zero entries of U.
                for (int j = k + 1; j < n; ++j)
                {
                    double *target = m + static_cast<std::ptrdiff_t>(j) * n;
                    const double u = target[k];
                    if (u == 0.0)
                        continue;
                    for (int i = k + 1; i < n; ++i)
                        target[i] -= column[i] * u;
                }
            }
            return sign;
        }

        /** b ← U⁻¹ L⁻¹ b for the factors of factorise(); entries of b before `first` are zero. */
        SINGULARIS_VECTOR_CLONES void substitute(const double *m, int n, double *b, int first)
        {
            // L y = b, column-oriented; entries before `first` stay zero.
            for (int k = first; k < n; ++k)
            {
                const double y = b[k];
                if (y == 0.0)
                    continue;
                const double *column = m + static_cast<std::ptrdiff_t>(k) * n;
                for (int i = k + 1; i < n; ++i)
                    b[i] -= column[i] * y;
            }
            // U x = y.
            for (int k = n - 1; k >= 0; --k)
            {
                const double *column = m + static_cast<std::ptrdiff_t>(k) * n;
                b[k] /= column[k];
                const double x = b[k];
                if (x == 0.0)
                    continue;
                for (int i = 0; i < k; ++i)
                    b[i] -= column[i] * x;
            }
        }

#undef SINGULARIS_VECTOR_CLONES
    }

    void DenseLu::compute(const Eigen::Ref<const Eigen::MatrixXd> &a)
    {
        lu_ = a;
        computeInPlace();
    }

    void DenseLu::computeInPlace()
    {
        const int n = size();
        swaps_.resize(static_cast<std::size_t>(n));
        rowCount_.assign(static_cast<std::size_t>(n), 0);
        sign_ = factorise(lu_.data(), n, swaps_.data(), rowCount_.data());
    }

    double DenseLu::determinant() const
    {
        double det = sign_;
        for (int k = 0; k < size(); ++k)
            det *= lu_(k, k);
        return det;
    }

    void DenseLu::solveInPlace(Eigen::Ref<Eigen::VectorXd> b) const
    {
        for (int k = 0; k < size(); ++k)
            std::swap(b[k], b[swaps_[static_cast<std::size_t>(k)]]);
        substitute(lu_.data(), size(), b.data(), 0);
    }

    void DenseLu::solveUnit(int r, Eigen::Ref<Eigen::VectorXd> x) const
    {
        x.setZero();
        x[r] = 1.0;
        for (int k = 0; k < size(); ++k)
            std::swap(x[k], x[swaps_[static_cast<std::size_t>(k)]]);
        int first = 0;
        while (x[first] == 0.0)
            ++first;
        substitute(lu_.data(), size(), x.data(), first);  // P e_r is zero above `first`: so is L⁻¹P e_r
    }
}
