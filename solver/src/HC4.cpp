#include "singularis/solver/HC4.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <map>

#include "singularis/solver/IntervalArithmetic.h"

namespace singularis::solver
{
    namespace
    {
        constexpr double kTwoPi = 6.283185307179586;
        constexpr double kPi = 3.141592653589793;

        /** \brief A few ulps of slack around an inverse-function value (asin, acos, roots). */
        double slack(double x)
        {
            return 16.0 * DBL_EPSILON * (1.0 + std::abs(x));
        }

        /** \brief x ∩ (t ⊘ d): the hull of x intersected with the extended quotient
            {a / b : a ∈ t, b ∈ d, b ≠ 0}, which is a union of two half-lines when 0 ∈ d. */
        Interval divideInto(const Interval &x, const Interval &t, const Interval &d)
        {
            if (!d.contains(0.0))
                return intersect(x, t / d);
            if (t.contains(0.0))
                return x;
            if (d.lo == 0.0 && d.hi == 0.0)
                return emptyInterval();
            // Without 0 in t the quotient avoids a neighbourhood of 0: (−∞, a] ∪ [b, ∞).
            double a = -kInfinity;  // upper end of the negative half-line (−∞ when absent)
            double b = kInfinity;   // lower end of the positive half-line (+∞ when absent)
            bool negative = false;
            bool positive = false;
            if (t.lo > 0.0)
            {
                if (d.lo < 0.0)
                {
                    negative = true;
                    a = roundUp(t.lo / d.lo);
                }
                if (d.hi > 0.0)
                {
                    positive = true;
                    b = roundDown(t.lo / d.hi);
                }
            }
            else
            {
                if (d.hi > 0.0)
                {
                    negative = true;
                    a = roundUp(t.hi / d.hi);
                }
                if (d.lo < 0.0)
                {
                    positive = true;
                    b = roundDown(t.hi / d.lo);
                }
            }
            Interval r = emptyInterval();
            if (negative)
                r = hull(r, intersect(x, {-kInfinity, a}));
            if (positive)
                r = hull(r, intersect(x, {b, kInfinity}));
            return r;
        }

        /** \brief Outward enclosure of the real n-th root of v ≥ 0. */
        double root(double v, int n, bool up)
        {
            if (std::isinf(v))
                return kInfinity;
            const double r = n == 2 ? std::sqrt(v) : n == 3 ? std::cbrt(v) : std::pow(v, 1.0 / n);
            const double s = n <= 3 ? slack(r) : 1e-12 * (1.0 + r);
            return up ? r + s : std::max(0.0, r - s);
        }

        /** \brief x ∩ {y : yⁿ ∈ t}. */
        Interval powerInto(const Interval &x, const Interval &t, int n)
        {
            if (n % 2 != 0)
            {
                const double lo = t.lo >= 0.0 ? root(t.lo, n, false) : -root(-t.lo, n, true);
                const double hi = t.hi >= 0.0 ? root(t.hi, n, true) : -root(-t.hi, n, false);
                return intersect(x, {lo, hi});
            }
            const Interval s = intersect(t, {0.0, kInfinity});
            if (isEmpty(s))
                return emptyInterval();
            const double lo = root(s.lo, n, false);
            const double hi = std::isinf(s.hi) ? kInfinity : root(s.hi, n, true);
            return hull(intersect(x, {lo, hi}), intersect(x, {-hi, -lo}));
        }

        /** \brief x ∩ {y : sin y ∈ t} (cosine: cos y ∈ t), the hull of the pieces per period. */
        Interval periodicInto(const Interval &x, const Interval &t, bool cosine)
        {
            const Interval s = intersect(t, {-1.0, 1.0});
            if (isEmpty(s))
                return emptyInterval();
            if (s.lo <= -1.0 && s.hi >= 1.0)
                return x;
            if (!(x.hi - x.lo < 2.0 * kTwoPi) || std::max(std::abs(x.lo), std::abs(x.hi)) > 1e6)
                return x;
            // One period of the preimage: [p1, p2] ∪ [p3, p4] (plus 2kπ).
            double p1, p2, p3, p4;
            if (cosine)
            {
                const double a = std::acos(s.hi);  // cos y ∈ s ⇔ |y| ∈ [acos s.hi, acos s.lo]
                const double b = std::acos(s.lo);
                p1 = -b;
                p2 = -a;
                p3 = a;
                p4 = b;
            }
            else
            {
                const double a = std::asin(s.lo);  // y ∈ [asin lo, asin hi] ∪ [π − asin hi, π − asin lo]
                const double b = std::asin(s.hi);
                p1 = a;
                p2 = b;
                p3 = kPi - b;
                p4 = kPi - a;
            }
            Interval r = emptyInterval();
            const double kmin = std::floor((x.lo - p4) / kTwoPi) - 1.0;
            const double kmax = std::ceil((x.hi - p1) / kTwoPi) + 1.0;
            for (double k = kmin; k <= kmax; k += 1.0)
            {
                const double shift = k * kTwoPi;
                const double q1 = p1 + shift, q2 = p2 + shift, q3 = p3 + shift, q4 = p4 + shift;
                r = hull(r, intersect(x, {q1 - slack(q1), q2 + slack(q2)}));
                r = hull(r, intersect(x, {q3 - slack(q3), q4 + slack(q4)}));
            }
            return r;
        }

        Expression linearExpression(const LinearForm &form)
        {
            Expression e = form.constant;
            for (std::size_t k = 0; k < form.variables.size(); ++k)
                e = e + form.coefficients[k] * Expression::variable(form.variables[k]);
            return e;
        }
    }  // namespace

    /** \brief Forward values, backward targets and the propagation queue. */
    struct HC4::Workspace final : ContractorWorkspace
    {
        std::vector<Interval> value;
        std::vector<Interval> target;
        std::vector<Interval> prefix;
        std::vector<Interval> suffix;
        std::vector<int> queue;  ///< circular buffer of constraint indices
        std::vector<char> queued;
        std::vector<double> widths;
    };

    HC4::HC4(const QuadraticForm &form, const HC4Options &options)
        : options_(options), dimension_(form.numVariables()), constraintsOf_(form.numVariables())
    {
        const System &system = form.system();
        for (const auto &eq : system.equations())
            compile(eq.function, {0.0, 0.0});
        for (const auto &ineq : system.inequalities())
            compile(ineq.function, {0.0, kInfinity});
        const int n = static_cast<int>(form.numOriginalVariables());
        for (std::size_t k = 0; k < form.auxiliaries().size(); ++k)
        {
            const AuxiliaryVariable &aux = form.auxiliaries()[k];
            const Expression w = Expression::variable(n + static_cast<int>(k));
            const Expression x = Expression::variable(std::max(aux.first, 0));
            switch (aux.kind)
            {
                case AuxiliaryVariable::Kind::Square:
                    compile(pow(x, 2) - w, {0.0, 0.0});
                    break;
                case AuxiliaryVariable::Kind::Bilinear:
                    compile(x * Expression::variable(aux.second) - w, {0.0, 0.0});
                    break;
                case AuxiliaryVariable::Kind::Sin:
                    compile(sin(x) - w, {0.0, 0.0});
                    break;
                case AuxiliaryVariable::Kind::Cos:
                    compile(cos(x) - w, {0.0, 0.0});
                    break;
                case AuxiliaryVariable::Kind::Sqrt:
                    compile(sqrt(x) - w, {0.0, 0.0});
                    break;
                case AuxiliaryVariable::Kind::Reciprocal:
                    compile(1.0 / x - w, {0.0, 0.0});
                    break;
                case AuxiliaryVariable::Kind::Linear:
                    break;  // its row of Λ follows
            }
        }
        for (std::size_t r = 0; r < form.equations().size(); ++r)
            if (form.equationOrigins()[r] < 0)
                compile(linearExpression(form.equations()[r]), {0.0, 0.0});
        for (std::size_t c = 0; c < constraints_.size(); ++c)
            for (int leaf : constraints_[c].variables)
                constraintsOf_[static_cast<std::size_t>(nodes_[static_cast<std::size_t>(leaf)].index)].push_back(static_cast<int>(c));
    }

    HC4::Op HC4::toOp(Expression::Kind kind)
    {
        switch (kind)
        {
            case Expression::Kind::Constant:
                return Op::Constant;
            case Expression::Kind::Variable:
                return Op::Variable;
            case Expression::Kind::Sum:
                return Op::Sum;
            case Expression::Kind::Product:
                return Op::Product;
            case Expression::Kind::Quotient:
                return Op::Quotient;
            case Expression::Kind::Power:
                return Op::Power;
            case Expression::Kind::Negation:
                return Op::Negation;
            case Expression::Kind::Sin:
                return Op::Sin;
            case Expression::Kind::Cos:
                return Op::Cos;
            case Expression::Kind::Sqrt:
                break;
        }
        return Op::Sqrt;
    }

    void HC4::compile(const Expression &e, Interval range)
    {
        Constraint c;
        c.begin = static_cast<int>(nodes_.size());
        c.range = range;
        std::map<const void *, int> seen;  // node identity: the address of its operand list
        std::map<int, int> leaves;
        const auto visit = [&](const auto &self, const Expression &x) -> int
        {
            const auto kind = x.kind();
            if (kind == Expression::Kind::Constant)
            {
                nodes_.push_back({Op::Constant, 0, 0, 0, x.constantValue()});
                return static_cast<int>(nodes_.size()) - 1;
            }
            if (kind == Expression::Kind::Variable)
            {
                const auto it = leaves.find(x.variableIndex());
                if (it != leaves.end())
                    return it->second;
                nodes_.push_back({Op::Variable, 0, 0, x.variableIndex(), 0.0});
                const int id = static_cast<int>(nodes_.size()) - 1;
                leaves.emplace(x.variableIndex(), id);
                c.variables.push_back(id);
                return id;
            }
            const void *identity = &x.operands();
            const auto it = seen.find(identity);
            if (it != seen.end())
                return it->second;
            std::vector<int> children;
            for (const auto &op : x.operands())
                children.push_back(self(self, op));
            if (kind == Expression::Kind::Product)
            {
                // x·x·y becomes x²·y: the projection of a square is exact, that of x·x is not.
                std::vector<int> factors;
                for (std::size_t i = 0; i < children.size(); ++i)
                {
                    if (std::find(children.begin(), children.begin() + static_cast<std::ptrdiff_t>(i), children[i]) !=
                        children.begin() + static_cast<std::ptrdiff_t>(i))
                        continue;
                    const int repeat = static_cast<int>(std::count(children.begin(), children.end(), children[i]));
                    if (repeat == 1)
                    {
                        factors.push_back(children[i]);
                        continue;
                    }
                    nodes_.push_back({Op::Power, static_cast<int>(operands_.size()), 1, repeat, 0.0});
                    operands_.push_back(children[i]);
                    factors.push_back(static_cast<int>(nodes_.size()) - 1);
                }
                if (factors.size() == 1)
                {
                    seen.emplace(identity, factors.front());
                    return factors.front();
                }
                children = std::move(factors);
            }
            Node node{toOp(kind), static_cast<int>(operands_.size()),
                      static_cast<int>(children.size()), kind == Expression::Kind::Power ? x.exponent() : 0, 0.0};
            operands_.insert(operands_.end(), children.begin(), children.end());
            maxArity_ = std::max(maxArity_, node.count);
            nodes_.push_back(node);
            const int id = static_cast<int>(nodes_.size()) - 1;
            seen.emplace(identity, id);
            return id;
        };
        visit(visit, e);
        c.end = static_cast<int>(nodes_.size());
        if (c.variables.empty())
            return;  // a constant constraint carries no information on the box
        constraints_.push_back(std::move(c));
    }

    std::unique_ptr<ContractorWorkspace> HC4::createWorkspace() const
    {
        auto ws = std::make_unique<Workspace>();
        ws->value.resize(nodes_.size());
        ws->target.resize(nodes_.size());
        ws->prefix.resize(static_cast<std::size_t>(maxArity_) + 1);
        ws->suffix.resize(static_cast<std::size_t>(maxArity_) + 1);
        ws->queue.resize(constraints_.size());
        ws->queued.resize(constraints_.size());
        ws->widths.resize(dimension_);
        return ws;
    }

    bool HC4::backward(const Node &node, Workspace &ws) const
    {
        const int *ops = operands_.data() + node.first;
        const Interval t = ws.target[static_cast<std::size_t>(&node - nodes_.data())];
        auto &tg = ws.target;
        const auto narrow = [&](int child, const Interval &projection)
        {
            if (nodes_[static_cast<std::size_t>(child)].op == Op::Constant)
                return !isEmpty(intersect(tg[static_cast<std::size_t>(child)], projection));
            Interval &x = tg[static_cast<std::size_t>(child)];
            x = intersect(x, projection);
            return !isEmpty(x);
        };
        switch (node.op)
        {
            case Op::Constant:
            case Op::Variable:
                return true;
            case Op::Sum:
            case Op::Product:
            {
                const bool sum = node.op == Op::Sum;
                const Interval neutral = sum ? Interval{0.0, 0.0} : Interval{1.0, 1.0};
                ws.prefix[0] = neutral;
                ws.suffix[static_cast<std::size_t>(node.count)] = neutral;
                for (int k = 0; k < node.count; ++k)
                {
                    const Interval &x = tg[static_cast<std::size_t>(ops[k])];
                    ws.prefix[static_cast<std::size_t>(k) + 1] = sum ? ws.prefix[static_cast<std::size_t>(k)] + x : ws.prefix[static_cast<std::size_t>(k)] * x;
                }
                for (int k = node.count - 1; k >= 0; --k)
                {
                    const Interval &x = tg[static_cast<std::size_t>(ops[k])];
                    ws.suffix[static_cast<std::size_t>(k)] = sum ? ws.suffix[static_cast<std::size_t>(k) + 1] + x : ws.suffix[static_cast<std::size_t>(k) + 1] * x;
                }
                for (int k = 0; k < node.count; ++k)
                {
                    const Interval &before = ws.prefix[static_cast<std::size_t>(k)];
                    const Interval &after = ws.suffix[static_cast<std::size_t>(k) + 1];
                    const Interval &x = tg[static_cast<std::size_t>(ops[k])];
                    const Interval projection = sum ? t - (before + after) : divideInto(x, t, before * after);
                    if (!narrow(ops[k], projection))
                        return false;
                }
                return true;
            }
            case Op::Quotient:
            {
                // a / b = t: a ∈ t·b, then b ∈ a ⊘ t.
                if (!narrow(ops[0], t * tg[static_cast<std::size_t>(ops[1])]))
                    return false;
                const Interval &b = tg[static_cast<std::size_t>(ops[1])];
                return narrow(ops[1], divideInto(b, tg[static_cast<std::size_t>(ops[0])], t));
            }
            case Op::Power:
            {
                const Interval &x = tg[static_cast<std::size_t>(ops[0])];
                return narrow(ops[0], powerInto(x, t, node.index));
            }
            case Op::Negation:
                return narrow(ops[0], -t);
            case Op::Sin:
            case Op::Cos:
            {
                const Interval &x = tg[static_cast<std::size_t>(ops[0])];
                return narrow(ops[0], periodicInto(x, t, node.op == Op::Cos));
            }
            case Op::Sqrt:
            {
                const Interval s = intersect(t, {0.0, kInfinity});
                if (isEmpty(s))
                    return false;
                return narrow(ops[0], sqr(s));
            }
        }
        return true;
    }

    bool HC4::revise(const Constraint &c, Box &box, Workspace &ws) const
    {
        auto &val = ws.value;
        for (int k = c.begin; k < c.end; ++k)
        {
            const Node &node = nodes_[static_cast<std::size_t>(k)];
            const int *ops = operands_.data() + node.first;
            const auto v = [&](int i) -> const Interval & { return val[static_cast<std::size_t>(ops[i])]; };
            Interval r;
            switch (node.op)
            {
                case Op::Constant:
                    r = {node.value, node.value};
                    break;
                case Op::Variable:
                    r = box[static_cast<std::size_t>(node.index)];
                    break;
                case Op::Sum:
                    r = v(0);
                    for (int i = 1; i < node.count; ++i)
                        r = r + v(i);
                    break;
                case Op::Product:
                    r = v(0);
                    for (int i = 1; i < node.count; ++i)
                        r = r * v(i);
                    break;
                case Op::Quotient:
                    r = v(0) / v(1);
                    break;
                case Op::Power:
                    r = pow(v(0), node.index);
                    break;
                case Op::Negation:
                    r = -v(0);
                    break;
                case Op::Sin:
                    r = sin(v(0));
                    break;
                case Op::Cos:
                    r = cos(v(0));
                    break;
                case Op::Sqrt:
                    r = sqrt(v(0));
                    break;
            }
            if (isEmpty(r))
                return false;  // outside the domain of a function everywhere in the box
            val[static_cast<std::size_t>(k)] = r;
        }
        const std::size_t root = static_cast<std::size_t>(c.end) - 1;
        const Interval projected = intersect(val[root], c.range);
        if (isEmpty(projected))
            return false;
        // Projections of an unchanged root contain the forward values: nothing to gain.
        if (projected.lo == val[root].lo && projected.hi == val[root].hi)
            return true;
        std::copy(val.begin() + c.begin, val.begin() + c.end, ws.target.begin() + c.begin);
        ws.target[root] = projected;
        for (int k = c.end - 1; k >= c.begin; --k)
            if (!backward(nodes_[static_cast<std::size_t>(k)], ws))
                return false;
        for (int leaf : c.variables)
            box[static_cast<std::size_t>(nodes_[static_cast<std::size_t>(leaf)].index)] = ws.target[static_cast<std::size_t>(leaf)];
        return true;
    }

    Contraction HC4::contract(Box &box, ContractorWorkspace &workspace) const
    {
        auto &ws = static_cast<Workspace &>(workspace);
        const std::size_t m = constraints_.size();
        if (m == 0)
            return Contraction::Unchanged;
        std::size_t head = 0;
        std::size_t size = m;
        for (std::size_t c = 0; c < m; ++c)
        {
            ws.queue[c] = static_cast<int>(c);
            ws.queued[c] = 1;
        }
        bool changed = false;
        const long limit = static_cast<long>(options_.maxRounds) * static_cast<long>(m);
        for (long revisions = 0; size > 0 && revisions < limit; ++revisions)
        {
            const int ci = ws.queue[head];
            head = (head + 1) % m;
            --size;
            ws.queued[static_cast<std::size_t>(ci)] = 0;
            const Constraint &c = constraints_[static_cast<std::size_t>(ci)];
            for (int leaf : c.variables)
            {
                const int v = nodes_[static_cast<std::size_t>(leaf)].index;
                ws.widths[static_cast<std::size_t>(v)] = box[static_cast<std::size_t>(v)].width();
            }
            if (!revise(c, box, ws))
                return Contraction::Empty;
            for (int leaf : c.variables)
            {
                const auto v = static_cast<std::size_t>(nodes_[static_cast<std::size_t>(leaf)].index);
                const double before = ws.widths[v];
                const double after = box[v].width();
                if (!(after < before))
                    continue;
                changed = true;
                if (!(before - after > options_.ratio * before) && std::isfinite(before))
                    continue;
                for (int other : constraintsOf_[v])
                {
                    if (other == ci || ws.queued[static_cast<std::size_t>(other)])
                        continue;
                    ws.queue[(head + size) % m] = other;
                    ++size;
                    ws.queued[static_cast<std::size_t>(other)] = 1;
                }
            }
        }
        return changed ? Contraction::Contracted : Contraction::Unchanged;
    }
}
