#include "singularis/solver/System.h"

#include <cmath>
#include <stdexcept>

namespace singularis::solver
{
    int System::addVariable(const std::string &name, Interval range)
    {
        if (variableIndex(name) >= 0)
            throw std::invalid_argument("variable '" + name + "' is defined twice");
        if (!std::isfinite(range.lo) || !std::isfinite(range.hi) || !(range.lo < range.hi))
            throw std::invalid_argument("variable '" + name + "' needs a range [lo, hi] with lo < hi");
        variables_.push_back({name, range});
        return static_cast<int>(variables_.size()) - 1;
    }

    void System::addEquation(const Expression &function, const std::string &label)
    {
        const int row = static_cast<int>(equations_.size());
        for (int column : function.variables())
        {
            if (column < 0 || column >= static_cast<int>(variables_.size()))
                throw std::invalid_argument("equation '" + label + "' uses an undefined variable");
            jacobianEntries_.push_back({row, column, function.derivative(column)});
        }
        equations_.push_back({function, label});
    }

    void System::addInequality(const Expression &function, const std::string &label)
    {
        for (int column : function.variables())
            if (column < 0 || column >= static_cast<int>(variables_.size()))
                throw std::invalid_argument("inequality '" + label + "' uses an undefined variable");
        inequalities_.push_back({function, label});
    }

    std::vector<std::string> System::variableNames() const
    {
        std::vector<std::string> names;
        names.reserve(variables_.size());
        for (const auto &v : variables_)
            names.push_back(v.name);
        return names;
    }

    int System::variableIndex(const std::string &name) const
    {
        for (std::size_t i = 0; i < variables_.size(); ++i)
            if (variables_[i].name == name)
                return static_cast<int>(i);
        return -1;
    }

    void System::evaluate(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::Ref<Eigen::VectorXd> f) const
    {
        for (std::size_t i = 0; i < equations_.size(); ++i)
            f[i] = equations_[i].function.evaluate(x.data());
    }

    Eigen::VectorXd System::evaluate(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        Eigen::VectorXd f(equations_.size());
        evaluate(x, f);
        return f;
    }

    double System::residual(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        double r = 0.0;
        for (const auto &e : equations_)
        {
            const double v = std::abs(e.function.evaluate(x.data()));
            if (!(v <= r))  // keeps NaN
                r = v;
        }
        return r;
    }

    Eigen::SparseMatrix<double> System::jacobian(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        std::vector<Eigen::Triplet<double>> triplets;
        triplets.reserve(jacobianEntries_.size());
        for (const auto &e : jacobianEntries_)
            triplets.emplace_back(e.row, e.column, e.derivative.evaluate(x.data()));
        Eigen::SparseMatrix<double> J(equations_.size(), variables_.size());
        J.setFromTriplets(triplets.begin(), triplets.end());
        return J;
    }

    void System::denseJacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::MatrixXd &out) const
    {
        out.setZero(equations_.size(), variables_.size());
        for (const auto &e : jacobianEntries_)
            out(e.row, e.column) = e.derivative.evaluate(x.data());
    }

    Eigen::VectorXd System::boxCentre() const
    {
        Eigen::VectorXd c(variables_.size());
        for (std::size_t i = 0; i < variables_.size(); ++i)
            c[i] = variables_[i].range.mid();
        return c;
    }
}
