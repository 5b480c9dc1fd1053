#include "singularis/mechanisms/SingularityClassification.h"

#include <cmath>

#include <Eigen/SVD>

namespace singularis::mechanisms
{
    namespace
    {
        Eigen::MatrixXd columns(const Eigen::MatrixXd &L, const std::vector<int> &cols)
        {
            Eigen::MatrixXd M(L.rows(), static_cast<Eigen::Index>(cols.size()));
            for (std::size_t i = 0; i < cols.size(); ++i)
                M.col(static_cast<Eigen::Index>(i)) = L.col(cols[i]);
            return M;
        }

        /** Orthonormal bases of the right kernel (M x = 0) and left kernel (Mᵀ y = 0) of M, with
            singular values ≤ threshold counted as zero. */
        struct Kernels
        {
            Eigen::MatrixXd right;
            Eigen::MatrixXd left;
        };

        Kernels kernels(const Eigen::MatrixXd &M, double threshold)
        {
            Kernels k;
            if (M.cols() == 0)
            {
                k.right.resize(0, 0);
                k.left = Eigen::MatrixXd::Identity(M.rows(), M.rows());
                return k;
            }
            Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
            const Eigen::VectorXd &s = svd.singularValues();
            Eigen::Index rank = 0;
            while (rank < s.size() && s[rank] > threshold)
                ++rank;
            k.right = svd.matrixV().rightCols(M.cols() - rank);
            k.left = svd.matrixU().rightCols(M.rows() - rank);
            return k;
        }

        double largestSingularValue(const Eigen::MatrixXd &M)
        {
            if (M.size() == 0)
                return 0.0;
            return Eigen::JacobiSVD<Eigen::MatrixXd>(M).singularValues()[0];
        }
    }

    std::vector<SingularitySet> classifyConfiguration(const Formulation &formulation, const Eigen::VectorXd &q,
                                                      double tolerance)
    {
        const VelocityEquation &v = formulation.velocity();
        const Eigen::MatrixXd L = v.evaluate(q);
        const double scale = std::max(largestSingularValue(L), 1e-300);
        const double zero = tolerance * scale;
        const double blockTolerance = std::sqrt(tolerance);
        const auto y = v.yColumns(), z = v.zColumns();
        const Eigen::Index nu = static_cast<Eigen::Index>(v.outputColumns.size());
        const Eigen::Index nv = static_cast<Eigen::Index>(v.inputColumns.size());
        const bool hasLy = formulation.hasInputs() && static_cast<int>(y.size()) == v.rows;
        const bool hasLz = formulation.hasOutputs() && static_cast<int>(z.size()) == v.rows;
        const bool inputs = formulation.hasInputs(), outputs = formulation.hasOutputs();

        std::vector<SingularitySet> types;
        Kernels ky, kz;
        if (hasLy)
            ky = kernels(columns(L, y), zero);
        if (hasLz)
            kz = kernels(columns(L, z), zero);
        const Eigen::MatrixXd Lu = columns(L, v.outputColumns), Lv = columns(L, v.inputColumns);

        if (hasLy && ky.right.cols() > 0)
            types.push_back(SingularitySet::Forward);
        if (hasLz && kz.right.cols() > 0)
            types.push_back(SingularitySet::Inverse);
        // z = (v, p) and y = (u, p): the first rows of a kernel basis are m_v (m_u).
        if (hasLz && inputs && kz.right.cols() > 0 && largestSingularValue(kz.right.topRows(nv)) > blockTolerance)
            types.push_back(SingularitySet::RI);
        if (hasLy && outputs && ky.right.cols() > 0 && largestSingularValue(ky.right.topRows(nu)) > blockTolerance)
            types.push_back(SingularitySet::RO);
        if (hasLy && ky.left.cols() > 0 && largestSingularValue(Lv.transpose() * ky.left) > blockTolerance * scale)
            types.push_back(SingularitySet::II);
        if (hasLz && kz.left.cols() > 0 && largestSingularValue(Lu.transpose() * kz.left) > blockTolerance * scale)
            types.push_back(SingularitySet::IO);
        if (inputs && outputs && kernels(columns(L, v.passiveColumns), zero).right.cols() > 0)
            types.push_back(SingularitySet::RPM);
        if (kernels(L, zero).left.cols() > 0)
            types.push_back(SingularitySet::IIM);
        return types;
    }
}
