#include "singularis/state_spaces/MechanismConstraint.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>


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
        /** Widening of the domain box, relative to each range's width: a configuration exactly on
            a range end stays inside, and a narrow range (b of a 3-RPR in metres, |b| ≤ 3e-6)
            keeps its meaning. */
        constexpr double kDomainMargin = 1e-9;

        std::pair<double, double> widened(double lo, double hi)
        {
            const double margin = kDomainMargin * (hi > lo ? hi - lo : std::max(1.0, std::abs(lo)));
            return {lo - margin, hi + margin};
        }

        /** Φ, then the extra equations. */
        std::vector<solver::Expression> configurationEquationsOf(const mechanisms::Formulation &f,
                                                                 const std::vector<solver::Expression> &extra)
        {
            std::vector<solver::Expression> equations;
            for (const auto &e : f.system().equations())
                equations.push_back(e.function);
            const int variables = static_cast<int>(f.system().numVariables());
            for (const auto &e : extra)
            {
                for (int v : e.variables())
                    if (v >= variables)
                        throw std::invalid_argument("an extra equation uses an undefined variable");
                equations.push_back(e);
            }
            return equations;
        }

        std::vector<solver::Expression> pick(const std::vector<solver::Expression> &all, const std::vector<int> &rows)
        {
            std::vector<solver::Expression> out;
            for (int r : rows)
                out.push_back(all[r]);
            return out;
        }
    }

    MechanismConstraint::MechanismConstraint(std::shared_ptr<const mechanisms::Formulation> formulation,
                                             const std::vector<solver::Expression> &extraEquations, Avoid watched,
                                             const std::vector<std::pair<double, double>> &auxiliary,
                                             int auxiliaryEquations, bool required, bool simplify)
      : MechanismConstraint(formulation, configurationEquationsOf(*formulation, extraEquations), watched, auxiliary,
                            auxiliaryEquations, required,
                            AffineElimination(configurationEquationsOf(*formulation, extraEquations),
                                              static_cast<int>(formulation->system().numVariables()), simplify))
    {
    }

    MechanismConstraint::MechanismConstraint(std::shared_ptr<const mechanisms::Formulation> formulation,
                                             std::vector<solver::Expression> equations, Avoid watched,
                                             const std::vector<std::pair<double, double>> &auxiliary,
                                             int auxiliaryEquations, bool required, AffineElimination elimination)
      : MinimumNormConstraint(static_cast<unsigned>(elimination.coordinates() + auxiliary.size()),
                              static_cast<unsigned>(elimination.keptEquations().size() + auxiliaryEquations), 1e-10)
      , formulation_(std::move(formulation))
      , variables_(static_cast<int>(formulation_->system().numVariables()))
      , equations_(std::move(equations))
      , elimination_(std::move(elimination))
      , watched_(watched)
      , bounds_(n_)
    {
        const std::vector<int> &kept = elimination_.keptEquations();
        std::vector<solver::Expression> derivatives;
        for (std::size_t row = 0; row < kept.size(); ++row)
            for (int v : equations_[kept[row]].variables())
            {
                const AffineElimination::Substitution &s = elimination_.substitution(v);
                if (s.coordinate < 0)
                    continue;
                jacobian_.push_back({static_cast<int>(row), s.coordinate, s.factor});
                derivatives.push_back(equations_[kept[row]].derivative(v));
            }
        equationTape_ = solver::ExpressionTape(pick(equations_, kept));
        eliminatedTape_ = solver::ExpressionTape(pick(equations_, elimination_.eliminatedEquations()));
        jacobianTape_ = solver::ExpressionTape(derivatives);
        jacobianValues_.resize(derivatives.size());
        tapeScratch_.resize(std::max({equationTape_.scratchSize(), eliminatedTape_.scratchSize(),
                                      jacobianTape_.scratchSize()}));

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

        const solver::System &system = formulation_->system();
        for (int v = 0; v < variables_; ++v)
        {
            const auto [lo, hi] = widened(system.variable(v).range.lo, system.variable(v).range.hi);
            variableLow_.push_back(lo);
            variableHigh_.push_back(hi);
        }
        const int nc = coordinateDimension();
        for (int i = 0; i < static_cast<int>(n_); ++i)
        {
            const auto [lo, hi] = i < nc ? std::pair{variableLow_[elimination_.keptVariables()[i]],
                                                     variableHigh_[elimination_.keptVariables()[i]]}
                                         : widened(auxiliary[i - nc].first, auxiliary[i - nc].second);
            bounds_.setLow(i, lo);
            bounds_.setHigh(i, hi);
        }
        configuration_.resize(variables_);
        fullGradient_.resize(variables_);
        gradientScratch_.resize(variables_);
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
        double det = 0.0;
        if (forward_ && inverse_)
        {
            // ∇(det_y det_z) = det_z ∇det_y + det_y ∇det_z.
            const double dy = forward_->valueAndGradient(q, fullGradient_);
            const double dz = inverse_->valueAndGradient(q, gradientScratch_);
            fullGradient_ = dz * fullGradient_ + dy * gradientScratch_;
            det = dy * dz;
        }
        else
            det = (forward_ ? *forward_ : *inverse_).valueAndGradient(q, fullGradient_);
        if (coordinateDimension() == variables_)
        {
            gradient = fullGradient_;
            return det;
        }
        // Chain rule through q = offset + factor·x (AffineElimination).
        gradient.setZero();
        for (int v = 0; v < variables_; ++v)
        {
            const AffineElimination::Substitution &s = elimination_.substitution(v);
            if (s.coordinate >= 0)
                gradient[s.coordinate] += s.factor * fullGradient_[v];
        }
        return det;
    }

    bool MechanismConstraint::inDomain(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        for (int i = 0; i < static_cast<int>(n_); ++i)
            if (!(x[i] >= bounds_.low[i] && x[i] <= bounds_.high[i]))
                return false;
        if (coordinateDimension() == variables_)
            return true;
        for (int v = 0; v < variables_; ++v)
        {
            const AffineElimination::Substitution &s = elimination_.substitution(v);
            if (s.coordinate >= 0 && elimination_.keptVariables()[s.coordinate] == v)
                continue;  // a coordinate, tested above
            const double q = s.coordinate < 0 ? s.offset : s.offset + s.factor * x[s.coordinate];
            if (!(q >= variableLow_[v] && q <= variableHigh_[v]))
                return false;
        }
        return true;
    }

    Eigen::VectorXd MechanismConstraint::configuration(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        Eigen::VectorXd q(variables_);
        elimination_.expand(x.data(), q.data());
        return q;
    }

    Eigen::VectorXd MechanismConstraint::expandedState(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        const int auxiliary = static_cast<int>(n_) - coordinateDimension();
        Eigen::VectorXd state(variables_ + auxiliary);
        elimination_.expand(x.data(), state.data());
        state.tail(auxiliary) = x.tail(auxiliary);
        return state;
    }

    Eigen::Map<const Eigen::VectorXd> MechanismConstraint::expand(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        if (coordinateDimension() == variables_)  // nothing eliminated: q is the head of x
            return Eigen::Map<const Eigen::VectorXd>(x.data(), variables_);
        elimination_.expand(x.data(), configuration_.data());
        return Eigen::Map<const Eigen::VectorXd>(configuration_.data(), variables_);
    }

    Eigen::VectorXd MechanismConstraint::coordinates(const Eigen::Ref<const Eigen::VectorXd> &q) const
    {
        Eigen::VectorXd x(coordinateDimension());
        elimination_.restrict(q.data(), x.data());
        return x;
    }

    double MechanismConstraint::residual(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        Eigen::VectorXd f(getCoDimension());
        function(x, f);
        double worst = f.size() ? f.lpNorm<Eigen::Infinity>() : 0.0;
        Eigen::VectorXd eliminated(elimination_.eliminatedEquations().size());
        eliminatedTape_.evaluate(expand(x).data(), eliminated.data(), tapeScratch_.data());
        for (double e : eliminated)
            worst = std::max(worst, std::isnan(e) ? INFINITY : std::abs(e));
        return std::isnan(worst) ? INFINITY : worst;
    }

    std::shared_ptr<ompl::base::RealVectorStateSpace> MechanismConstraint::createAmbientSpace() const
    {
        auto space = std::make_shared<ompl::base::RealVectorStateSpace>(n_);
        space->setBounds(bounds_);
        return space;
    }

    void MechanismConstraint::configurationFunction(const double *q, Eigen::Ref<Eigen::VectorXd> out) const
    {
        equationTape_.evaluate(q, out.data(), tapeScratch_.data());
    }

    void MechanismConstraint::configurationJacobian(const double *q, Eigen::Ref<Eigen::MatrixXd> out) const
    {
        jacobianTape_.evaluate(q, jacobianValues_.data(), tapeScratch_.data());
        for (std::size_t i = 0; i < jacobian_.size(); ++i)
            out(jacobian_[i].row, jacobian_[i].column) += jacobian_[i].factor * jacobianValues_[i];
    }
}
