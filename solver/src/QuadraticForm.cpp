#include "singularis/solver/QuadraticForm.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

#include "singularis/solver/IntervalArithmetic.h"
#include "singularis/solver/IntervalEvaluation.h"
#include "singularis/solver/Polynomial.h"

namespace singularis::solver
{
    namespace
    {
        using Kind = AuxiliaryVariable::Kind;

        /** \brief m with one occurrence of each index of \e factor removed (factor must divide m). */
        Monomial quotient(const Monomial &m, const Monomial &factor)
        {
            Monomial rest;
            std::size_t k = 0;
            for (int v : m)
            {
                if (k < factor.size() && factor[k] == v)
                    ++k;
                else
                    rest.push_back(v);
            }
            return rest;
        }

        bool divides(const Monomial &factor, const Monomial &m)
        {
            return std::includes(m.begin(), m.end(), factor.begin(), factor.end());
        }

        /** \brief The "half" of a monomial whose exponents are all even, or an empty monomial. */
        Monomial half(const Monomial &m)
        {
            Monomial h;
            for (std::size_t k = 0; k < m.size(); k += 2)
            {
                if (k + 1 >= m.size() || m[k] != m[k + 1])
                    return {};
                h.push_back(m[k]);
            }
            return h;
        }

        Interval operation(Kind kind, const Interval &x, const Interval &y)
        {
            switch (kind)
            {
                case Kind::Square:
                    return sqr(x);
                case Kind::Bilinear:
                    return x * y;
                case Kind::Sin:
                    return sin(x);
                case Kind::Cos:
                    return cos(x);
                case Kind::Sqrt:
                    return sqrt(x);
                case Kind::Reciprocal:
                    return Interval{1.0, 1.0} / x;
                case Kind::Linear:
                    break;
            }
            return entireInterval();
        }
    }  // namespace

    double LinearForm::evaluate(const double *x) const
    {
        double sum = constant;
        for (std::size_t k = 0; k < variables.size(); ++k)
            sum += coefficients[k] * x[variables[k]];
        return sum;
    }

    /** \brief The state of the reduction: which auxiliary stands for which function, argument or
        monomial, so that every recurring one is shared. */
    struct QuadraticForm::Builder
    {
        QuadraticForm &form;
        std::map<std::pair<int, int>, int> functions;  ///< (kind, operand) → extended index
        std::map<Polynomial, int> arguments;           ///< argument polynomial → Linear auxiliary
        std::map<Monomial, int> monomials;             ///< degree ≥ 2 → Square/Bilinear auxiliary
        std::vector<std::pair<int, Polynomial>> definitions;  ///< Linear w = P, as a row P − w = 0

        int add(AuxiliaryVariable aux)
        {
            form.names_.push_back(aux.name);
            form.auxiliaries_.push_back(std::move(aux));
            return static_cast<int>(form.names_.size()) - 1;
        }

        Expression definitionOf(int v) const
        {
            const int n = static_cast<int>(form.numOriginalVariables());
            return v < n ? Expression::variable(v) : form.auxiliaries_[static_cast<std::size_t>(v - n)].definition;
        }

        /** \brief An extended variable equal to \e p: p itself when it is one variable, else a
            (shared) Linear auxiliary defined by the row p − w = 0. */
        int single(const Polynomial &p, const Expression &definition)
        {
            if (p.terms().size() == 1 && p.terms().begin()->first.size() == 1 && p.terms().begin()->second == 1.0)
                return p.terms().begin()->first.front();
            const auto it = arguments.find(p);
            if (it != arguments.end())
                return it->second;
            const int w = add({Kind::Linear, -1, -1, definition, "[" + p.toExpression().toString(form.names_) + "]"});
            arguments.emplace(p, w);
            definitions.emplace_back(w, p);
            return w;
        }

        int function(Kind kind, int operand, const Expression &definition)
        {
            const auto key = std::make_pair(static_cast<int>(kind), operand);
            const auto it = functions.find(key);
            if (it != functions.end())
                return it->second;
            const std::string &x = form.names_[static_cast<std::size_t>(operand)];
            const std::string name = kind == Kind::Sin  ? "sin(" + x + ")" :
                                     kind == Kind::Cos  ? "cos(" + x + ")" :
                                     kind == Kind::Sqrt ? "sqrt(" + x + ")" :
                                                          "1/(" + x + ")";
            const int w = add({kind, operand, -1, definition, name});
            functions.emplace(key, w);
            return w;
        }

        /** \brief Expands \e e into a polynomial over the extended variables (Sect. 3.3.1). */
        Polynomial expand(const Expression &e)
        {
            const auto &ops = e.operands();
            switch (e.kind())
            {
                case Expression::Kind::Constant:
                    return e.constantValue();
                case Expression::Kind::Variable:
                    return Polynomial::variable(e.variableIndex());
                case Expression::Kind::Sum:
                {
                    Polynomial p;
                    for (const auto &op : ops)
                        p += expand(op);
                    return p;
                }
                case Expression::Kind::Product:
                {
                    Polynomial p = 1.0;
                    for (const auto &op : ops)
                        p = p * expand(op);
                    return p;
                }
                case Expression::Kind::Power:
                    return pow(expand(ops[0]), e.exponent());
                case Expression::Kind::Negation:
                    return -expand(ops[0]);
                case Expression::Kind::Quotient:
                {
                    const Polynomial denominator = expand(ops[1]);
                    Polynomial numerator = expand(ops[0]);
                    if (denominator.degree() == 0)
                    {
                        const double factor = 1.0 / denominator.constant();
                        if (!std::isfinite(factor))
                            throw std::invalid_argument("QuadraticForm: division by zero in " +
                                                        e.toString(form.system_.variableNames()));
                        return numerator *= factor;
                    }
                    const int r = function(Kind::Reciprocal, single(denominator, ops[1]), 1.0 / ops[1]);
                    return numerator * Polynomial::variable(r);
                }
                case Expression::Kind::Sin:
                case Expression::Kind::Cos:
                case Expression::Kind::Sqrt:
                {
                    const Polynomial argument = expand(ops[0]);
                    const Kind kind = e.kind() == Expression::Kind::Sin ? Kind::Sin :
                                      e.kind() == Expression::Kind::Cos ? Kind::Cos :
                                                                          Kind::Sqrt;
                    if (argument.degree() == 0)
                    {
                        const double c = argument.constant();
                        const double value = kind == Kind::Sin ? std::sin(c) : kind == Kind::Cos ? std::cos(c) : std::sqrt(c);
                        if (!std::isfinite(value))
                            throw std::invalid_argument("QuadraticForm: sqrt of a negative constant in " +
                                                        e.toString(form.system_.variableNames()));
                        return value;
                    }
                    return Polynomial::variable(function(kind, single(argument, ops[0]), e));
                }
            }
            return 0.0;
        }

        std::string monomialName(const Monomial &m) const
        {
            std::string name;
            for (std::size_t k = 0; k < m.size();)
            {
                std::size_t e = k;
                while (e < m.size() && m[e] == m[k])
                    ++e;
                if (!name.empty())
                    name += '*';
                name += form.names_[static_cast<std::size_t>(m[k])];
                if (e - k > 1)
                    name += '^' + std::to_string(e - k);
                k = e;
            }
            return name;
        }

        int variableOf(const Monomial &m)
        {
            return m.size() == 1 ? m.front() : monomial(m);
        }

        /** \brief The auxiliary of a monomial of degree ≥ 2, created from two lower-degree factors
            (and shared) when it does not exist yet. */
        int monomial(const Monomial &m)
        {
            const auto it = monomials.find(m);
            if (it != monomials.end())
                return it->second;
            Monomial s = half(m);
            if (s.empty())
            {
                // A factor whose cofactor is a variable or an existing auxiliary.
                for (std::size_t k = 0; k < m.size() && s.empty(); ++k)
                {
                    if (k > 0 && m[k] == m[k - 1])
                        continue;
                    const Monomial rest = quotient(m, {m[k]});
                    if (rest.size() == 1 || monomials.count(rest) != 0)
                        s = {m[k]};
                }
                for (auto j = monomials.begin(); j != monomials.end() && s.empty(); ++j)
                    if (j->first.size() < m.size() && divides(j->first, m))
                    {
                        const Monomial rest = quotient(m, j->first);
                        if (rest.size() == 1 || monomials.count(rest) != 0)
                            s = j->first;
                    }
                if (s.empty())
                    s = {m.front()};
            }
            const int a = variableOf(s);
            const int b = variableOf(quotient(m, s));
            AuxiliaryVariable aux;
            if (a == b)
                aux = {Kind::Square, a, -1, pow(definitionOf(a), 2), monomialName(m)};
            else
                aux = {Kind::Bilinear, std::min(a, b), std::max(a, b), definitionOf(a) * definitionOf(b), monomialName(m)};
            const int w = add(std::move(aux));
            monomials.emplace(m, w);
            return w;
        }

        LinearForm linearise(const Polynomial &p)
        {
            LinearForm form;
            for (const auto &[m, c] : p.terms())
            {
                if (m.empty())
                {
                    form.constant += c;
                    continue;
                }
                form.variables.push_back(variableOf(m));
                form.coefficients.push_back(c);
            }
            return form;
        }
    };

    QuadraticForm::QuadraticForm(const System &system) : system_(system), names_(system.variableNames())
    {
        Builder builder{*this, {}, {}, {}, {}};
        const int n = static_cast<int>(numOriginalVariables());

        // Phase 1: expansion; non-polynomial subexpressions become auxiliaries.
        std::vector<Polynomial> equations;
        for (const auto &eq : system_.equations())
            equations.push_back(builder.expand(eq.function));
        std::vector<Polynomial> inequalities;
        for (const auto &ineq : system_.inequalities())
            inequalities.push_back(builder.expand(ineq.function));

        std::vector<Polynomial> rows;  // defining rows and implied identities, all "= 0"
        for (const auto &[w, p] : builder.definitions)
            rows.push_back(p - Polynomial::variable(w));
        for (const auto &[key, w] : builder.functions)
        {
            const auto kind = static_cast<Kind>(key.first);
            const int u = key.second;
            const Polynomial W = Polynomial::variable(w);
            if (kind == Kind::Sin)
            {
                const auto c = builder.functions.find({static_cast<int>(Kind::Cos), u});
                if (c != builder.functions.end())
                    rows.push_back(W * W + Polynomial::variable(c->second) * Polynomial::variable(c->second) - 1.0);
            }
            else if (kind == Kind::Sqrt)
                rows.push_back(W * W - Polynomial::variable(u));
            else if (kind == Kind::Reciprocal)
                rows.push_back(W * Polynomial::variable(u) - 1.0);
        }

        // Phase 2: auxiliaries of the monomials by increasing degree, so that a product of higher
        // degree can reuse a lower-degree one.
        std::vector<Monomial> monomials;
        for (const auto *list : {&equations, &inequalities, &rows})
            for (const auto &p : *list)
                for (const auto &[m, c] : p.terms())
                    if (m.size() >= 2)
                        monomials.push_back(m);
        std::sort(monomials.begin(), monomials.end(), [](const Monomial &a, const Monomial &b)
                  { return a.size() != b.size() ? a.size() < b.size() : a < b; });
        for (const auto &m : monomials)
            builder.monomial(m);

        for (std::size_t i = 0; i < equations.size(); ++i)
        {
            equations_.push_back(builder.linearise(equations[i]));
            origins_.push_back(static_cast<int>(i));
        }
        for (const auto &p : rows)
        {
            equations_.push_back(builder.linearise(p));
            origins_.push_back(-1);
        }
        for (const auto &p : inequalities)
            inequalities_.push_back(builder.linearise(p));

        // Initial bounds (Sect. 3.3.2): operands always precede the auxiliary they define.
        box_.resize(names_.size());
        for (int i = 0; i < n; ++i)
            box_[static_cast<std::size_t>(i)] = system_.variable(i).range;
        const Box original(box_.begin(), box_.begin() + n);
        for (std::size_t k = 0; k < auxiliaries_.size(); ++k)
        {
            const AuxiliaryVariable &aux = auxiliaries_[k];
            Interval bound = evaluateInterval(aux.definition, original);
            if (aux.kind != Kind::Linear)
            {
                const Interval y = aux.second >= 0 ? box_[static_cast<std::size_t>(aux.second)] : Interval{};
                bound = intersect(bound, operation(aux.kind, box_[static_cast<std::size_t>(aux.first)], y));
            }
            box_[static_cast<std::size_t>(n) + k] = bound;
        }
    }

    std::vector<double> QuadraticForm::extend(const double *x) const
    {
        const std::size_t n = numOriginalVariables();
        std::vector<double> point(x, x + n);
        point.resize(numVariables());
        for (std::size_t k = 0; k < auxiliaries_.size(); ++k)
            point[n + k] = auxiliaries_[k].definition.evaluate(x);
        return point;
    }
}
