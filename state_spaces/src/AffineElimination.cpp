#include "singularis/state_spaces/AffineElimination.h"

#include <algorithm>
#include <cmath>

namespace singularis::state_spaces
{
    namespace
    {
        /** A coefficient this close to ±1 counts as a unit one (level 2 of the CuikSuite). */
        constexpr double kUnitTolerance = 1e-12;

        struct Term
        {
            int variable;
            double coefficient;
        };

        /** The terms and constant of an affine equation in one or two variables, or false. */
        bool readAffine(const solver::Expression &e, std::vector<Term> &terms, double &constant)
        {
            const std::vector<int> variables = e.variables();
            if (variables.empty() || variables.size() > 2)
                return false;
            terms.clear();
            for (int v : variables)
            {
                const solver::Expression d = e.derivative(v);
                if (!d.isConstant())
                    return false;
                terms.push_back({v, d.constantValue()});
            }
            const std::vector<double> zero(variables.back() + 1, 0.0);
            constant = e.evaluate(zero.data());
            return std::isfinite(constant);
        }
    }

    AffineElimination::AffineElimination(const std::vector<solver::Expression> &equations, int variables, bool simplify)
    {
        // While reading: q_v = offset + factor·q_u with u a kept variable (u = v) or −1.
        std::vector<Substitution> by(variables);
        for (int v = 0; v < variables; ++v)
            by[v] = {v, 1.0, 0.0};
        std::vector<Term> terms;
        for (int row = 0; row < static_cast<int>(equations.size()); ++row)
        {
            double constant = 0.0;
            if (!simplify || !readAffine(equations[row], terms, constant))
            {
                keptEquations_.push_back(row);
                continue;
            }
            // Substitute the earlier eliminations: Σ a_i (o_i + f_i q_{u_i}) + c = 0.
            std::vector<Term> reduced;
            double scale = 0.0;
            for (const Term &t : terms)
            {
                const Substitution &s = by[t.variable];
                constant += t.coefficient * s.offset;
                scale = std::max(scale, std::abs(t.coefficient));
                if (s.coordinate < 0)
                    continue;
                auto same = std::find_if(reduced.begin(), reduced.end(),
                                         [&](const Term &r) { return r.variable == s.coordinate; });
                if (same == reduced.end())
                    reduced.push_back({s.coordinate, t.coefficient * s.factor});
                else
                    same->coefficient += t.coefficient * s.factor;
            }
            reduced.erase(std::remove_if(reduced.begin(), reduced.end(),
                                         [&](const Term &r) { return std::abs(r.coefficient) <= 1e-14 * scale; }),
                          reduced.end());
            Substitution eliminated{};
            int gone = -1;
            if (reduced.size() == 1)
            {
                gone = reduced[0].variable;
                eliminated = {-1, 0.0, -constant / reduced[0].coefficient};
            }
            else if (reduced.size() == 2)
            {
                for (int k : {1, 0})  // the higher index first
                {
                    const int i = reduced[0].variable > reduced[1].variable ? 1 - k : k;
                    if (std::abs(std::abs(reduced[i].coefficient) - 1.0) <= kUnitTolerance)
                    {
                        const Term &v = reduced[i], &u = reduced[1 - i];
                        gone = v.variable;
                        eliminated = {u.variable, -u.coefficient / v.coefficient, -constant / v.coefficient};
                        break;
                    }
                }
            }
            if (gone < 0)
            {
                keptEquations_.push_back(row);  // no variable left (redundant) or no unit coefficient
                continue;
            }
            eliminatedEquations_.push_back(row);
            for (Substitution &s : by)
                if (s.coordinate == gone)
                    s = {eliminated.coordinate, s.factor * eliminated.factor, s.offset + s.factor * eliminated.offset};
        }
        std::vector<int> coordinateOf(variables, -1);
        for (int v = 0; v < variables; ++v)
            if (by[v].coordinate == v)
            {
                coordinateOf[v] = static_cast<int>(kept_.size());
                kept_.push_back(v);
            }
        substitutions_.resize(variables);
        for (int v = 0; v < variables; ++v)
        {
            const Substitution &s = by[v];
            substitutions_[v] = s.coordinate < 0 ? Substitution{-1, 0.0, s.offset}
                                                 : Substitution{coordinateOf[s.coordinate], s.factor, s.offset};
        }
    }

    void AffineElimination::expand(const double *x, double *q) const
    {
        for (std::size_t v = 0; v < substitutions_.size(); ++v)
        {
            const Substitution &s = substitutions_[v];
            q[v] = s.coordinate < 0 ? s.offset : s.offset + s.factor * x[s.coordinate];
        }
    }

    void AffineElimination::restrict(const double *q, double *x) const
    {
        for (std::size_t k = 0; k < kept_.size(); ++k)
            x[k] = q[kept_[k]];
    }
}
