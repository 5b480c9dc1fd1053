#include "singularis/solver/System.h"

#include <atomic>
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
        compiled_.reset();
        return static_cast<int>(variables_.size()) - 1;
    }

    void System::setAuxiliary(int index, bool auxiliary)
    {
        variables_.at(static_cast<std::size_t>(index)).auxiliary = auxiliary;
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
        compiled_.reset();
    }

    const System::Compiled &System::compiled() const
    {
        // Lazily compiled; concurrent first calls may both compile, and one result is kept.
        std::shared_ptr<const Compiled> c = std::atomic_load(&compiled_);
        if (!c)
        {
            std::vector<Expression> values, derivatives;
            for (const auto &e : equations_)
                values.push_back(e.function);
            for (const auto &e : jacobianEntries_)
                derivatives.push_back(e.derivative);
            c = std::make_shared<const Compiled>(Compiled{ExpressionTape(values), ExpressionTape(derivatives)});
            std::atomic_store(&compiled_, c);
        }
        return *c;
    }

    namespace
    {
        /** Per-thread scratch memory of tape evaluations: no allocation once it has grown. */
        double *scratch(std::size_t size)
        {
            thread_local std::vector<double> buffer;
            if (buffer.size() < size)
                buffer.resize(size);
            return buffer.data();
        }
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
        const ExpressionTape &tape = compiled().values;
        if (f.innerStride() == 1)
            tape.evaluate(x.data(), f.data(), scratch(tape.scratchSize() + f.size()));
        else
        {
            double *buffer = scratch(tape.scratchSize() + f.size());
            tape.evaluate(x.data(), buffer + tape.scratchSize(), buffer);
            for (Eigen::Index i = 0; i < f.size(); ++i)
                f[i] = buffer[tape.scratchSize() + i];
        }
    }

    Eigen::VectorXd System::evaluate(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        Eigen::VectorXd f(equations_.size());
        evaluate(x, f);
        return f;
    }

    double System::residual(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        const Eigen::VectorXd f = evaluate(x);
        double r = 0.0;
        for (Eigen::Index i = 0; i < f.size(); ++i)
        {
            const double v = std::abs(f[i]);
            if (!(v <= r))  // keeps NaN
                r = v;
        }
        return r;
    }

    Eigen::SparseMatrix<double> System::jacobian(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        const ExpressionTape &tape = compiled().jacobian;
        double *buffer = scratch(tape.scratchSize() + jacobianEntries_.size());
        double *values = buffer + tape.scratchSize();
        tape.evaluate(x.data(), values, buffer);
        std::vector<Eigen::Triplet<double>> triplets;
        triplets.reserve(jacobianEntries_.size());
        for (std::size_t k = 0; k < jacobianEntries_.size(); ++k)
            triplets.emplace_back(jacobianEntries_[k].row, jacobianEntries_[k].column, values[k]);
        Eigen::SparseMatrix<double> J(equations_.size(), variables_.size());
        J.setFromTriplets(triplets.begin(), triplets.end());
        return J;
    }

    void System::denseJacobian(const Eigen::Ref<const Eigen::VectorXd> &x, Eigen::MatrixXd &out) const
    {
        const ExpressionTape &tape = compiled().jacobian;
        double *buffer = scratch(tape.scratchSize() + jacobianEntries_.size());
        double *values = buffer + tape.scratchSize();
        tape.evaluate(x.data(), values, buffer);
        out.setZero(equations_.size(), variables_.size());
        for (std::size_t k = 0; k < jacobianEntries_.size(); ++k)
            out(jacobianEntries_[k].row, jacobianEntries_[k].column) = values[k];
    }

    Eigen::VectorXd System::boxCentre() const
    {
        Eigen::VectorXd c(variables_.size());
        for (std::size_t i = 0; i < variables_.size(); ++i)
            c[i] = variables_[i].range.mid();
        return c;
    }
}
