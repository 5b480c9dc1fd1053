#include "singularis/mechanisms/SingularitySystem.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "singularis/solver/IntervalEvaluation.h"

namespace singularis::mechanisms
{
    namespace
    {
        using solver::Expression;

        bool isZero(const Expression &e)
        {
            return e.isConstant() && e.constantValue() == 0.0;
        }

        /** A linear condition A λ = r in λ, with symbolic coefficients A(q): rows of A are
            equations, columns λ components. `rate[i]` ≥ 0 marks an inhomogeneous row i whose right
            side is a new rate variable (IO, II); such rows never eliminate components. */
        struct KernelCondition
        {
            std::vector<std::vector<Expression>> A;
            std::vector<std::string> rowNames;
            std::vector<std::string> componentNames;
            std::vector<bool> inhomogeneous;
            bool transposed = false;
            std::vector<bool> live;     ///< per component: kept
            std::vector<bool> keepRow;  ///< per row: still an equation
            int eliminated = 0;

            int liveCount() const
            {
                int n = 0;
                for (const bool l : live)
                    n += l ? 1 : 0;
                return n;
            }

            /** The λ components the solver searches: the live ones less one per homogeneous row
                of two constant entries, which its affine elimination removes (for the velocity
                row of a two-variable affine equation of Φ, e.g. m_q1 − m_p = 0). */
            int searchedCount() const
            {
                int n = liveCount();
                for (std::size_t r = 0; r < A.size(); ++r)
                {
                    if (!keepRow[r] || inhomogeneous[r])
                        continue;
                    int entries = 0;
                    bool constant = true;
                    for (std::size_t c = 0; c < live.size(); ++c)
                        if (live[c] && !isZero(A[r][c]))
                        {
                            ++entries;
                            constant = constant && A[r][c].isConstant();
                        }
                    n -= constant && entries == 2 ? 1 : 0;
                }
                return n;
            }
        };

        /** The condition on the columns `cols` of L: L_cols λ = 0 (λ indexes the columns) or, when
            transposed, L_colsᵀ λ = 0 (λ indexes the rows of L). */
        KernelCondition kernelCondition(const VelocityEquation &L, const std::vector<int> &cols, bool transposed)
        {
            KernelCondition k;
            const int rows = transposed ? static_cast<int>(cols.size()) : L.rows;
            const int comps = transposed ? L.rows : static_cast<int>(cols.size());
            k.A.assign(rows, std::vector<Expression>(comps));
            for (int r = 0; r < L.rows; ++r)
                for (std::size_t c = 0; c < cols.size(); ++c)
                    (transposed ? k.A[c][r] : k.A[r][c]) = L.at(r, cols[c]);
            for (int i = 0; i < L.rows; ++i)
                (transposed ? k.componentNames : k.rowNames).push_back("row " + std::to_string(i + 1));
            for (const int c : cols)
                (transposed ? k.rowNames : k.componentNames).push_back("m." + L.columnNames[c]);
            k.inhomogeneous.assign(rows, false);
            k.transposed = transposed;
            k.live.assign(comps, true);
            k.keepRow.assign(rows, true);
            return k;
        }

        /** A homogeneous row whose only live entry is a non-zero constant forces that component to
            zero; drop both, and rows left without live entries, until nothing changes. */
        void eliminate(KernelCondition &k)
        {
            for (bool changed = true; changed;)
            {
                changed = false;
                for (std::size_t r = 0; r < k.A.size(); ++r)
                {
                    if (!k.keepRow[r] || k.inhomogeneous[r])
                        continue;
                    int count = 0, last = -1;
                    for (std::size_t c = 0; c < k.live.size(); ++c)
                        if (k.live[c] && !isZero(k.A[r][c]))
                        {
                            ++count;
                            last = static_cast<int>(c);
                        }
                    if (count == 0)
                    {
                        k.keepRow[r] = false;
                        changed = true;
                    }
                    else if (count == 1 && k.A[r][last].isConstant())
                    {
                        k.keepRow[r] = false;
                        k.live[last] = false;
                        ++k.eliminated;
                        changed = true;
                    }
                }
            }
        }

        std::string uniqueName(const solver::System &system, std::string name)
        {
            while (system.variableIndex(name) >= 0)
                name = "_" + name;
            return name;
        }

        std::string dimensions(const VelocityEquation &L, const std::vector<int> &cols)
        {
            return std::to_string(L.rows) + " x " + std::to_string(cols.size());
        }

        void checkRequirements(const Formulation &f, SingularitySet set)
        {
            const std::string what = toString(set) + " singularities";
            const SingularitySetRequirements need = requirements(set);
            if (need.inputs && !f.hasInputs())
                throw std::invalid_argument(what + " need inputs: the file has none");
            if (need.outputs && !f.hasOutputs())
                throw std::invalid_argument(what + " need outputs: the file has none");
            const VelocityEquation &L = f.velocity();
            const bool needsLy = set == SingularitySet::Forward || set == SingularitySet::RO || set == SingularitySet::II;
            const bool needsLz = set == SingularitySet::Inverse || set == SingularitySet::RI || set == SingularitySet::IO;
            if (needsLy && static_cast<int>(L.yColumns().size()) != L.rows)
                throw std::invalid_argument(what + " need a square L_y = [L_u L_p]: it is " + dimensions(L, L.yColumns()) +
                                            " (is the mechanism non-redundant? run the mobility check first)");
            if (needsLz && static_cast<int>(L.zColumns().size()) != L.rows)
                throw std::invalid_argument(what + " need a square L_z = [L_v L_p]: it is " + dimensions(L, L.zColumns()) +
                                            " (is the mechanism non-redundant? run the mobility check first)");
        }

        std::vector<int> concat(const std::vector<int> &a, const std::vector<int> &b, const std::vector<int> &c = {})
        {
            std::vector<int> r = a;
            r.insert(r.end(), b.begin(), b.end());
            r.insert(r.end(), c.begin(), c.end());
            return r;
        }

        /** The λ-equation of the set: which columns, which form, which equation number, which
            components (RI, RO) or inhomogeneous rows (IO, II) carry the nonzero condition. */
        struct SetDefinition
        {
            std::vector<int> columns;
            bool transposed = false;
            bool choosable = false;     ///< Forward, Inverse: either form has the same q-set
            std::string equation;       ///< "(2.7)"
            std::string matrix;         ///< "L_y"
            std::vector<int> nonzero;   ///< RI/RO: positions among `columns`; IO/II: rows of Lᵀ
            std::string rateName;       ///< "mu" / "mv" for IO/II
        };

        SetDefinition definition(const VelocityEquation &L, SingularitySet set)
        {
            SetDefinition d;
            auto positions = [](std::size_t from, std::size_t count) {
                std::vector<int> p;
                for (std::size_t i = 0; i < count; ++i)
                    p.push_back(static_cast<int>(from + i));
                return p;
            };
            switch (set)
            {
                case SingularitySet::Forward:
                    d = {L.yColumns(), false, true, "(2.7)", "L_y", {}, {}};
                    break;
                case SingularitySet::Inverse:
                    d = {L.zColumns(), false, true, "(2.8)", "L_z", {}, {}};
                    break;
                case SingularitySet::RI:
                    d = {L.zColumns(), false, false, "(2.12)", "L_z", positions(0, L.inputColumns.size()), {}};
                    break;
                case SingularitySet::RO:
                    d = {L.yColumns(), false, false, "(2.13)", "L_y", positions(0, L.outputColumns.size()), {}};
                    break;
                case SingularitySet::IO:
                    d = {concat(L.outputColumns, L.inputColumns, L.passiveColumns), true, false, "(2.14)", "L",
                         positions(0, L.outputColumns.size()), "mu"};
                    break;
                case SingularitySet::II:
                    d = {concat(L.outputColumns, L.inputColumns, L.passiveColumns), true, false, "(2.15)", "L",
                         positions(L.outputColumns.size(), L.inputColumns.size()), "mv"};
                    break;
                case SingularitySet::RPM:
                    d = {L.passiveColumns, false, false, "(2.16)", "L_p", {}, {}};
                    break;
                case SingularitySet::IIM:
                    d = {concat(L.outputColumns, L.inputColumns, L.passiveColumns), true, false, "(2.17)", "L", {}, {}};
                    break;
                case SingularitySet::CSpace:
                    break;
            }
            return d;
        }
    }

    SingularitySystem buildSingularitySystem(const Formulation &formulation, SingularitySet set,
                                             const SingularitySystemOptions &options)
    {
        checkRequirements(formulation, set);
        if (!(options.epsilon > 0.0) || !std::isfinite(options.epsilon))
            throw std::invalid_argument("epsilon of (3.21)/(3.22) must be positive and finite");

        SingularitySystem s;
        s.set = set;
        s.configuration = formulation.system();
        for (const Expression &e : options.extraEquations)
            s.configuration.addEquation(e, "fixed");
        for (const Expression &g : options.extraInequalities)
            s.configuration.addInequality(g, "fixed branch");
        s.system = s.configuration;
        s.configurationVariables = static_cast<int>(formulation.system().numVariables());
        s.configurationEquations = static_cast<int>(s.configuration.numEquations());
        std::ostringstream description;
        description << "Phi = 0 (" << s.configurationEquations << " equations in " << s.configurationVariables
                    << " variables)";
        if (set == SingularitySet::CSpace)
        {
            s.description = "C-space: " + description.str();
            return s;
        }

        const VelocityEquation &L = formulation.velocity();
        const SetDefinition d = definition(L, set);
        KernelCondition k = kernelCondition(L, d.columns, d.transposed);
        const bool rates = !d.rateName.empty();
        if (rates)
            for (const int r : d.nonzero)
                k.inhomogeneous[r] = true;
        eliminate(k);
        if (d.choosable && options.allowTransposed)
        {
            KernelCondition t = kernelCondition(L, d.columns, true);
            eliminate(t);
            if (t.searchedCount() < k.searchedCount())
                k = std::move(t);
        }
        s.transposed = k.transposed;
        s.eliminated = k.eliminated;

        // λ ∈ [−1, 1]^k: the unit-norm condition bounds every component.
        std::vector<int> variableOf(k.live.size(), -1);
        for (std::size_t c = 0; c < k.live.size(); ++c)
            if (k.live[c])
            {
                const std::string name = uniqueName(s.system, "lambda" + std::to_string(s.lambda.size() + 1));
                variableOf[c] = s.system.addVariable(name, {-1.0, 1.0});
                s.lambda.push_back(variableOf[c]);
                s.lambdaMeaning.push_back(k.componentNames[c]);
            }

        auto rowExpression = [&](std::size_t r) {
            Expression sum;
            for (std::size_t c = 0; c < k.live.size(); ++c)
                if (k.live[c] && !isZero(k.A[r][c]))
                    sum += k.A[r][c] * Expression::variable(variableOf[c]);
            return sum;
        };
        const std::string form = d.matrix + (s.transposed ? "^T" : "") + " lambda";
        s.kernelEquation = rates ? form + " = " + (set == SingularitySet::IO ? "(m_u, 0, 0)" : "(0, m_v, 0)") : form + " = 0";

        // Rate variables first (IO, II): their ranges come from the λ-box, Sect. 3.3.2.
        std::vector<int> rateOf(k.A.size(), -1);
        if (rates)
        {
            const solver::Box box = [&] {
                solver::Box b;
                for (const auto &v : s.system.variables())
                    b.push_back(v.range);
                return b;
            }();
            for (const int r : d.nonzero)
            {
                solver::Interval range = solver::evaluateInterval(rowExpression(r), box);
                if (!std::isfinite(range.lo) || !std::isfinite(range.hi))
                    throw std::invalid_argument("the range of " + d.rateName + "." + k.rowNames[r].substr(2) +
                                                " (interval evaluation of a column of L^T lambda) is unbounded");
                if (!(range.hi - range.lo > 1e-12))
                    range = {range.lo - 1e-9, range.hi + 1e-9};
                rateOf[r] = s.system.addVariable(uniqueName(s.system, d.rateName + "." + k.rowNames[r].substr(2)), range);
                s.rates.push_back(rateOf[r]);
            }
        }

        int kernelRows = 0;
        for (std::size_t r = 0; r < k.A.size(); ++r)
            if (k.keepRow[r])
            {
                Expression e = rowExpression(r);
                if (rateOf[r] >= 0)
                    e -= Expression::variable(rateOf[r]);
                s.system.addEquation(e, d.equation + " " + s.kernelEquation + ", " + k.rowNames[r]);
                ++kernelRows;
            }
        Expression norm(-1.0);
        for (const int v : s.lambda)
            norm += Expression::variable(v) * Expression::variable(v);
        s.system.addEquation(norm, d.equation + " lambda^T lambda = 1");

        description << ", " << s.kernelEquation << " (" << kernelRows << " equations), lambda^T lambda = 1; "
                    << s.lambda.size() << " lambda components";
        if (k.eliminated)
            description << " (" << k.eliminated << " more forced to zero by constant rows and dropped)";

        // Nonzero conditions (3.21)/(3.22) as g ≥ 0.
        if (!d.nonzero.empty())
        {
            Expression g(-options.epsilon);
            int terms = 0;
            for (const int i : d.nonzero)
            {
                const int v = rates ? rateOf[i] : variableOf[i];
                if (v < 0)
                    continue;
                g += Expression::variable(v) * Expression::variable(v);
                ++terms;
            }
            const bool inputs = set == SingularitySet::RI || set == SingularitySet::II;
            const std::string condition = inputs ? "(3.21) m_v^T m_v >= eps" : "(3.22) m_u^T m_u >= eps";
            s.system.addInequality(g, condition);
            description << ", " << condition << " (eps = " << options.epsilon << ", " << terms << " terms)";
            if (rates)
                description << "; " << s.rates.size() << " " << d.rateName << " variables bounded by interval "
                            << "evaluation of " << d.matrix << "^T lambda";
        }
        s.description = "Eq. " + d.equation + " " + toString(set) + " singularities: " + description.str();
        return s;
    }
}
