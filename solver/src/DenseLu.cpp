#include "singularis/solver/DenseLu.h"

#include <cmath>
#include <utility>

namespace singularis::solver
{
    namespace
    {
        constexpr double kPivotThreshold = 0.1;
    }

    void DenseLu::compute(const Eigen::Ref<const Eigen::MatrixXd> &a)
    {
        lu_ = a;
        const int n = size();
        swaps_.resize(static_cast<std::size_t>(n));
        sign_ = 1;
        double *m = lu_.data();
        rowCount_.assign(static_cast<std::size_t>(n), 0);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                rowCount_[static_cast<std::size_t>(i)] += m[static_cast<std::ptrdiff_t>(j) * n + i] != 0.0;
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
                    if (std::abs(column[i]) >= kPivotThreshold * largest &&
                        (pivot < 0 || rowCount_[static_cast<std::size_t>(i)] < rowCount_[static_cast<std::size_t>(pivot)]))
                        pivot = i;
            }
            swaps_[static_cast<std::size_t>(k)] = pivot;
            if (pivot != k)
            {
                sign_ = -sign_;
                std::swap(rowCount_[static_cast<std::size_t>(k)], rowCount_[static_cast<std::size_t>(pivot)]);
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
        substitute(b.data(), 0);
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
        substitute(x.data(), first);  // P e_r is zero above `first`: so is L⁻¹P e_r
    }

    void DenseLu::substitute(double *b, int first) const
    {
        const int n = size();
        const double *m = lu_.data();
        // L y = Pb, column-oriented; entries of b before `first` are zero and stay so.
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
}
