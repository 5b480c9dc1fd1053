#include "singularis/solver/AffineElimination.h"

#include <algorithm>
#include <cmath>

#include "singularis/solver/IntervalArithmetic.h"
#include "singularis/solver/IntervalEvaluation.h"

namespace singularis::solver
{
    namespace
    {
        /** Coefficients below this fraction of their row's scale are cancellation noise. */
        constexpr double kCancellation = 1e-12;

        /** An affine row Σ a_j·x_j + c over the system's variables (dense). */
        struct AffineRow
        {
            std::vector<double> a;
            double c = 0.0;
        };

        /** The row of an equation of degree 1: its derivatives are its constant coefficients. */
        AffineRow affineRow(const Expression &f, std::size_t n)
        {
            AffineRow row;
            row.a.assign(n, 0.0);
            for (const int v : f.variables())
                row.a[static_cast<std::size_t>(v)] = f.derivative(v).constantValue();
            const std::vector<double> zero(n, 0.0);
            row.c = f.evaluate(zero.data());
            return row;
        }

        double scale(const AffineRow &row)
        {
            double s = std::abs(row.c);
            for (const double a : row.a)
                s = std::max(s, std::abs(a));
            return s;
        }

        /** Replaces x_k in \e row by its \e definition (a row without x_k). */
        void substitute(AffineRow &row, int k, const AffineRow &definition)
        {
            const double factor = row.a[static_cast<std::size_t>(k)];
            if (factor == 0.0)
                return;
            row.a[static_cast<std::size_t>(k)] = 0.0;
            for (std::size_t j = 0; j < row.a.size(); ++j)
                row.a[j] += factor * definition.a[j];
            row.c += factor * definition.c;
        }
    }

    AffineElimination::AffineElimination(const System &system) : system_(system)
    {
        const std::size_t n = system.numVariables();
        // definition[k]: x_k = Σ_j a_j·x_j + c over variables that are not eliminated (a_k = 0).
        std::vector<AffineRow> definition(n);
        std::vector<bool> eliminated(n, false);
        std::vector<int> order;  // eliminated variables, in elimination order
        std::vector<bool> used(system.numEquations(), false);
        std::vector<AffineRow> redundant;  // cancelled rows that keep a constant (inconsistent)
        std::vector<int> redundantEquation;

        std::vector<int> affine;  // equations of degree 1, and their rows
        std::vector<AffineRow> rows;
        for (std::size_t e = 0; e < system.numEquations(); ++e)
            if (system.equations()[e].function.polynomialDegree() == 1)
            {
                affine.push_back(static_cast<int>(e));
                rows.push_back(affineRow(system.equations()[e].function, n));
            }
        // Passes over the affine rows until none is left with one or two variables: eliminating
        // x_k = c·x_j + d keeps the linear relaxation as tight as it was (x_k² becomes c²·x_j² +
        // …, relaxed over the same box), which a combination of three or more variables would not.
        for (bool progress = true; progress;)
        {
            progress = false;
            for (std::size_t r = 0; r < affine.size(); ++r)
            {
                const int e = affine[r];
                if (used[static_cast<std::size_t>(e)])
                    continue;
                AffineRow row = rows[r];
                const double original = scale(row);
                for (const int k : order)
                    substitute(row, k, definition[static_cast<std::size_t>(k)]);
                int pivot = -1, count = 0;
                double best = 0.0;
                for (std::size_t j = 0; j < n; ++j)
                {
                    if (std::abs(row.a[j]) <= kCancellation * original)
                    {
                        row.a[j] = 0.0;
                        continue;
                    }
                    ++count;
                    const double m = std::abs(row.a[j]);
                    const Variable &candidate = system.variable(static_cast<int>(j));
                    // An auxiliary variable goes first: eliminating it leaves the sized one
                    // to be searched (and bisected) in its place.
                    const bool auxiliaryFirst = pivot >= 0 && candidate.auxiliary && !system.variable(pivot).auxiliary;
                    const bool sameKind = pivot < 0 || candidate.auxiliary == system.variable(pivot).auxiliary;
                    const bool wider = pivot >= 0 && m >= (1.0 - 1e-9) * best &&
                                       candidate.range.width() > system.variable(pivot).range.width();
                    if (auxiliaryFirst || (sameKind && (m > (1.0 + 1e-9) * best || wider)))
                    {
                        pivot = static_cast<int>(j);
                        best = auxiliaryFirst ? m : std::max(best, m);
                    }
                }
                if (count > 2)
                    continue;
                used[static_cast<std::size_t>(e)] = true;
                progress = true;
                if (pivot < 0)
                {
                    if (std::abs(row.c) > kCancellation * original)
                    {
                        redundant.push_back(row);
                        redundantEquation.push_back(e);
                    }
                    continue;
                }
                // x_p = −(a_j·x_j + c) / a_p, then x_p leaves every earlier definition.
                const auto p = static_cast<std::size_t>(pivot);
                AffineRow def = row;
                const double ap = def.a[p];
                def.a[p] = 0.0;
                for (double &a : def.a)
                    a = -a / ap;
                def.c = -def.c / ap;
                for (const int k : order)
                    substitute(definition[static_cast<std::size_t>(k)], pivot, def);
                definition[p] = std::move(def);
                eliminated[p] = true;
                order.push_back(pivot);
            }
        }
        if (order.empty() || order.size() == n)
            return;  // nothing to eliminate, or a linear system with no variable left to search

        std::vector<int> reducedIndex(n, -1);
        for (std::size_t i = 0; i < n; ++i)
            if (!eliminated[i])
            {
                reducedIndex[i] = static_cast<int>(kept_.size());
                kept_.push_back(static_cast<int>(i));
                const Variable &v = system.variable(static_cast<int>(i));
                reduced_.setAuxiliary(reduced_.addVariable(v.name, v.range), v.auxiliary);
            }

        std::vector<Expression> values(n);
        const auto affineExpression = [&](const AffineRow &row) {
            Expression sum = row.c;
            for (std::size_t j = 0; j < n; ++j)
                if (row.a[j] != 0.0)
                    sum += row.a[j] * Expression::variable(reducedIndex[j]);
            return sum;
        };
        for (std::size_t i = 0; i < n; ++i)
            if (!eliminated[i])
                values[i] = Expression::variable(reducedIndex[i]);
        for (const int k : order)
        {
            const AffineRow &row = definition[static_cast<std::size_t>(k)];
            values[static_cast<std::size_t>(k)] = affineExpression(row);
            Definition d{k, {}, {}, row.c};
            for (std::size_t j = 0; j < n; ++j)
                if (row.a[j] != 0.0)
                {
                    d.kept.push_back(reducedIndex[j]);
                    d.coefficients.push_back(row.a[j]);
                }
            definitions_.push_back(std::move(d));
        }

        for (std::size_t e = 0; e < system.numEquations(); ++e)
            if (!used[e])
                reduced_.addEquation(system.equations()[e].function.substitute(values), system.equations()[e].label);
        for (std::size_t r = 0; r < redundant.size(); ++r)
            reduced_.addEquation(redundant[r].c, system.equations()[static_cast<std::size_t>(redundantEquation[r])].label);
        for (const auto &g : system.inequalities())
            reduced_.addInequality(g.function.substitute(values), g.label);

        Box keptRanges;
        for (const int i : kept_)
            keptRanges.push_back(system.variable(i).range);
        for (const auto &d : definitions_)
        {
            const Variable &x = system.variable(d.variable);
            const Interval range = evaluate(d, keptRanges);
            const Expression &value = values[static_cast<std::size_t>(d.variable)];
            if (range.lo < x.range.lo)
                reduced_.addInequality(value - x.range.lo, "range of " + x.name);
            if (range.hi > x.range.hi)
                reduced_.addInequality(x.range.hi - value, "range of " + x.name);
        }
    }

    Interval AffineElimination::evaluate(const Definition &d, const Box &reducedBox) const
    {
        Interval sum{d.constant, d.constant};
        for (std::size_t j = 0; j < d.kept.size(); ++j)
            sum = sum + d.coefficients[j] * reducedBox[static_cast<std::size_t>(d.kept[j])];
        return sum;
    }

    Box AffineElimination::expand(const Box &reducedBox) const
    {
        if (definitions_.empty())
            return reducedBox;
        Box box(system_.numVariables());
        for (std::size_t j = 0; j < kept_.size(); ++j)
            box[static_cast<std::size_t>(kept_[j])] = reducedBox[j];
        for (const auto &d : definitions_)
        {
            const Interval value = evaluate(d, reducedBox);
            const Interval inside = intersect(value, system_.variable(d.variable).range);
            box[static_cast<std::size_t>(d.variable)] = isEmpty(inside) ? value : inside;
        }
        return box;
    }

    double AffineElimination::widestEliminatedSide(const Box &reducedBox, int &contributor) const
    {
        double widest = 0.0;
        for (const auto &d : definitions_)
        {
            if (system_.variable(d.variable).auxiliary)
                continue;
            double side = 0.0, largest = -1.0;
            int j = -1;
            for (std::size_t t = 0; t < d.kept.size(); ++t)
            {
                const double part = std::abs(d.coefficients[t]) * reducedBox[static_cast<std::size_t>(d.kept[t])].width();
                side += part;
                if (part > largest)
                {
                    largest = part;
                    j = d.kept[t];
                }
            }
            if (side > widest)
            {
                widest = side;
                contributor = j;
            }
        }
        return widest;
    }
}
