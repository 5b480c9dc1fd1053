#include "singularis/state_spaces/MechanismConstraint.h"

#include <cmath>
#include <stdexcept>

#include "singularis/state_spaces/MinimumNormProjection.h"

namespace singularis::state_spaces
{
    std::string toString(Avoid avoid)
    {
        switch (avoid)
        {
            case Avoid::Forward:
                return "forward";
            case Avoid::Inverse:
                return "inverse";
            case Avoid::Both:
                return "both";
        }
        return {};
    }

    std::optional<Avoid> parseAvoid(const std::string &text)
    {
        for (Avoid a : {Avoid::Forward, Avoid::Inverse, Avoid::Both})
            if (toString(a) == text)
                return a;
        return std::nullopt;
    }

    namespace
    {
        unsigned ambientDimension(const mechanisms::Formulation &f, std::size_t auxiliary)
        {
            return static_cast<unsigned>(f.system().numVariables() + auxiliary);
        }

        unsigned coDimension(const mechanisms::Formulation &f, std::size_t extra, int auxiliaryEquations)
        {
            return static_cast<unsigned>(f.system().numEquations() + extra + auxiliaryEquations);
        }

        /** Widening of the domain box, relative to each range's width: a configuration exactly on
            a range end stays inside, and a narrow range (b of a 3-RPR in metres, |b| ≤ 3e-6)
            keeps its meaning. */
        constexpr double kDomainMargin = 1e-9;
    }

    MechanismConstraint::MechanismConstraint(std::shared_ptr<const mechanisms::Formulation> formulation,
                                             const std::vector<solver::Expression> &extraEquations, Avoid watched,
                                             const std::vector<std::pair<double, double>> &auxiliary,
                                             int auxiliaryEquations, bool required)
      : ompl::base::Constraint(ambientDimension(*formulation, auxiliary.size()),
                               coDimension(*formulation, extraEquations.size(), auxiliaryEquations), 1e-10)
      , formulation_(std::move(formulation))
      , variables_(static_cast<int>(formulation_->system().numVariables()))
      , watched_(watched)
      , bounds_(n_)
    {
        const solver::System &system = formulation_->system();
        for (const auto &e : system.equations())
            equations_.push_back(e.function);
        for (const auto &e : extraEquations)
        {
            for (int v : e.variables())
                if (v >= variables_)
                    throw std::invalid_argument("an extra equation uses an undefined variable");
            equations_.push_back(e);
        }
        std::vector<solver::Expression> derivatives;
        for (std::size_t row = 0; row < equations_.size(); ++row)
            for (int column : equations_[row].variables())
            {
                jacobian_.push_back({static_cast<int>(row), column});
                derivatives.push_back(equations_[row].derivative(column));
            }
        equationTape_ = solver::ExpressionTape(equations_);
        jacobianTape_ = solver::ExpressionTape(derivatives);
        jacobianValues_.resize(derivatives.size());
        tapeScratch_.resize(std::max(equationTape_.scratchSize(), jacobianTape_.scratchSize()));

        const mechanisms::VelocityEquation &L = formulation_->velocity();
        if (watched != Avoid::Inverse)
        {
            if (formulation_->hasInputs())
                forward_.emplace(L, L.yColumns(), variables_);
            else if (required)
                throw std::invalid_argument("avoiding forward singularities needs inputs (L_y)");
        }
        if (watched != Avoid::Forward)
        {
            if (formulation_->hasOutputs())
                inverse_.emplace(L, L.zColumns(), variables_);
            else if (required)
                throw std::invalid_argument("avoiding inverse singularities needs outputs (L_z)");
        }

        for (int i = 0; i < static_cast<int>(n_); ++i)
        {
            const double lo = i < variables_ ? system.variable(i).range.lo : auxiliary[i - variables_].first;
            const double hi = i < variables_ ? system.variable(i).range.hi : auxiliary[i - variables_].second;
            const double margin = kDomainMargin * (hi > lo ? hi - lo : std::max(1.0, std::abs(lo)));
            bounds_.setLow(i, lo - margin);
            bounds_.setHigh(i, hi + margin);
        }
        gradientScratch_.resize(variables_);
        projectF_.resize(getCoDimension());
        projectJ_.resize(getCoDimension(), n_);
    }

    bool MechanismConstraint::project(Eigen::Ref<Eigen::VectorXd> x) const
    {
        return projectMinimumNorm(*this, x, projectF_, projectJ_);
    }

    double MechanismConstraint::determinant(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        double det = 1.0;
        if (forward_)
            det *= forward_->value(q);
        if (inverse_)
            det *= inverse_->value(q);
        return det;
    }

    double MechanismConstraint::determinantAndGradient(const Eigen::Ref<const Eigen::VectorXd> &q,
                                                       Eigen::Ref<Eigen::VectorXd> gradient) const
    {
        if (forward_ && inverse_)
        {
            // ∇(det_y det_z) = det_z ∇det_y + det_y ∇det_z.
            const double dy = forward_->valueAndGradient(q, gradient);
            const double dz = inverse_->valueAndGradient(q, gradientScratch_);
            gradient = dz * gradient + dy * gradientScratch_;
            return dy * dz;
        }
        return (forward_ ? *forward_ : *inverse_).valueAndGradient(q, gradient);
    }

    bool MechanismConstraint::inDomain(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        for (int i = 0; i < static_cast<int>(n_); ++i)
            if (!(x[i] >= bounds_.low[i] && x[i] <= bounds_.high[i]))
                return false;
        return true;
    }

    std::shared_ptr<ompl::base::RealVectorStateSpace> MechanismConstraint::createAmbientSpace() const
    {
        auto space = std::make_shared<ompl::base::RealVectorStateSpace>(n_);
        space->setBounds(bounds_);
        return space;
    }

    void MechanismConstraint::configurationFunction(const double *x, Eigen::Ref<Eigen::VectorXd> out) const
    {
        equationTape_.evaluate(x, out.data(), tapeScratch_.data());
    }

    void MechanismConstraint::configurationJacobian(const double *x, Eigen::Ref<Eigen::MatrixXd> out) const
    {
        jacobianTape_.evaluate(x, jacobianValues_.data(), tapeScratch_.data());
        for (std::size_t i = 0; i < jacobian_.size(); ++i)
            out(jacobian_[i].row, jacobian_[i].column) = jacobianValues_[i];
    }
}
