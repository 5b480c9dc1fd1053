#include "singularis/solver/Expression.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <climits>
#include <cmath>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "singularis/solver/IntegerPower.h"

namespace singularis::solver
{
    /** \brief Shared node of a non-constant expression, plus the simplifying constructors. */
    struct Expression::Node
    {
        using Cache = std::unordered_map<const Node *, Expression>;

        Kind kind;
        /** \brief Variable index (Kind::Variable) or exponent (Kind::Power). */
        int index;
        std::vector<Expression> operands;
        /** \brief Sorted unique variable indices of the subtree. */
        std::vector<int> variables;

        /** \brief Wraps a new node without simplification. */
        static Expression make(Kind kind, std::vector<Expression> operands, int index = 0);

        static Expression sum(const std::vector<Expression> &terms);
        static Expression product(const std::vector<Expression> &factors);
        static Expression quotient(const Expression &numerator, const Expression &denominator);
        static Expression power(const Expression &base, int exponent);
        static Expression negation(const Expression &operand);
        /** \brief Sin, Cos or Sqrt of \e argument. */
        static Expression function(Kind kind, const Expression &argument);

        static Expression differentiate(const Expression &e, int variable, Cache &cache);
        static Expression substitute(const Expression &e, const std::vector<Expression> &values, Cache &cache);
    };

    namespace
    {
        double applyFunction(Expression::Kind kind, double x)
        {
            if (kind == Expression::Kind::Sin)
                return std::sin(x);
            if (kind == Expression::Kind::Cos)
                return std::cos(x);
            return std::sqrt(x);
        }

        /** \brief Binding strength of the text written for \e e (higher binds tighter). */
        int precedence(const Expression &e)
        {
            switch (e.kind())
            {
                case Expression::Kind::Constant:
                    return std::isfinite(e.constantValue()) && std::signbit(e.constantValue()) ? 3 : 5;
                case Expression::Kind::Sum:
                    return 1;
                case Expression::Kind::Product:
                case Expression::Kind::Quotient:
                    return 2;
                case Expression::Kind::Negation:
                    return 3;
                case Expression::Kind::Power:
                    return 4;
                case Expression::Kind::Variable:
                case Expression::Kind::Sin:
                case Expression::Kind::Cos:
                case Expression::Kind::Sqrt:
                    break;
            }
            return 5;
        }

        std::string formatConstant(double value)
        {
            if (std::isnan(value))
                return "(0/0)";
            if (std::isinf(value))
                return value > 0.0 ? "(1/0)" : "(-1/0)";
            char buffer[32];
            const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
            return std::string(buffer, result.ptr);
        }

        /** \brief True if \e e is written with a leading minus, which -e removes. */
        bool hasLeadingMinus(const Expression &e)
        {
            if (e.isConstant())
                return !std::isnan(e.constantValue()) && std::signbit(e.constantValue());
            if (e.kind() == Expression::Kind::Product || e.kind() == Expression::Kind::Quotient)
                return hasLeadingMinus(e.operands().front());
            return e.kind() == Expression::Kind::Negation;
        }

        void write(const Expression &e, int minPrecedence, const std::vector<std::string> &names,
                   std::string &out)
        {
            const bool parenthesize = precedence(e) < minPrecedence;
            if (parenthesize)
                out += '(';
            const auto &ops = e.operands();
            switch (e.kind())
            {
                case Expression::Kind::Constant:
                    out += formatConstant(e.constantValue());
                    break;
                case Expression::Kind::Variable:
                    if (static_cast<std::size_t>(e.variableIndex()) >= names.size())
                        throw std::out_of_range("Expression::toString: no name for variable " +
                                                std::to_string(e.variableIndex()));
                    out += names[static_cast<std::size_t>(e.variableIndex())];
                    break;
                case Expression::Kind::Sum:
                    write(ops.front(), 2, names, out);
                    for (std::size_t i = 1; i < ops.size(); ++i)
                    {
                        const bool minus = hasLeadingMinus(ops[i]);
                        out += minus ? " - " : " + ";
                        write(minus ? -ops[i] : ops[i], 2, names, out);
                    }
                    break;
                case Expression::Kind::Product:
                    write(ops.front(), 2, names, out);
                    for (std::size_t i = 1; i < ops.size(); ++i)
                    {
                        out += " * ";
                        write(ops[i], 4, names, out);
                    }
                    break;
                case Expression::Kind::Quotient:
                    write(ops[0], 2, names, out);
                    out += " / ";
                    write(ops[1], 4, names, out);
                    break;
                case Expression::Kind::Power:
                    write(ops[0], 5, names, out);
                    out += '^' + std::to_string(e.exponent());
                    break;
                case Expression::Kind::Negation:
                    out += '-';
                    write(ops[0], 2, names, out);
                    break;
                case Expression::Kind::Sin:
                case Expression::Kind::Cos:
                case Expression::Kind::Sqrt:
                    out += e.kind() == Expression::Kind::Sin ? "sin(" :
                           e.kind() == Expression::Kind::Cos ? "cos(" :
                                                               "sqrt(";
                    write(ops[0], 1, names, out);
                    out += ')';
                    break;
            }
            if (parenthesize)
                out += ')';
        }

        /** \brief Polynomial degree, or -1; throws std::overflow_error beyond INT_MAX. */
        long long degree(const Expression &e)
        {
            const auto checked = [](long long d)
            {
                if (d > INT_MAX)
                    throw std::overflow_error("polynomial degree exceeds INT_MAX");
                return d;
            };
            long long result = -1;
            switch (e.kind())
            {
                case Expression::Kind::Constant:
                    result = 0;
                    break;
                case Expression::Kind::Variable:
                    result = 1;
                    break;
                case Expression::Kind::Sum:
                case Expression::Kind::Product:
                    result = 0;
                    for (const auto &op : e.operands())
                    {
                        const long long d = degree(op);
                        if (d < 0)
                            return -1;
                        result = e.kind() == Expression::Kind::Sum ? std::max(result, d) : checked(result + d);
                    }
                    break;
                case Expression::Kind::Quotient:
                    if (e.operands()[1].isConstant())
                        result = degree(e.operands()[0]);
                    break;
                case Expression::Kind::Power:
                    result = degree(e.operands()[0]);
                    if (result > 0)
                        result = checked(result * e.exponent());
                    break;
                case Expression::Kind::Negation:
                    result = degree(e.operands()[0]);
                    break;
                case Expression::Kind::Sin:
                case Expression::Kind::Cos:
                case Expression::Kind::Sqrt:
                    break;
            }
            return result;
        }
    }  // namespace

    Expression Expression::Node::make(Kind kind, std::vector<Expression> operands, int index)
    {
        std::vector<int> variables;
        if (kind == Kind::Variable)
            variables.push_back(index);
        for (const auto &op : operands)
            if (op.node_)
                variables.insert(variables.end(), op.node_->variables.begin(), op.node_->variables.end());
        std::sort(variables.begin(), variables.end());
        variables.erase(std::unique(variables.begin(), variables.end()), variables.end());
        return Expression(std::make_shared<const Node>(Node{kind, index, std::move(operands), std::move(variables)}));
    }

    Expression Expression::Node::sum(const std::vector<Expression> &terms)
    {
        std::vector<Expression> out;
        double constant = 0.0;
        const auto add = [&](const Expression &t)
        {
            if (t.isConstant())
                constant += t.value_;
            else
                out.push_back(t);
        };
        for (const auto &t : terms)
        {
            if (t.kind() == Kind::Sum)
                std::for_each(t.node_->operands.begin(), t.node_->operands.end(), add);
            else
                add(t);
        }
        if (out.empty())
            return constant;
        if (constant != 0.0)
            out.emplace_back(constant);
        return out.size() == 1 ? out.front() : make(Kind::Sum, std::move(out));
    }

    Expression Expression::Node::product(const std::vector<Expression> &factors)
    {
        std::vector<Expression> out;
        double constant = 1.0;
        const auto add = [&](const Expression &f)
        {
            if (f.isConstant())
                constant *= f.value_;
            else
                out.push_back(f);
        };
        for (const auto &factor : factors)
        {
            const Expression *f = &factor;
            if (f->kind() == Kind::Negation)
            {
                constant = -constant;
                f = &f->node_->operands.front();
            }
            if (f->kind() == Kind::Product)
                std::for_each(f->node_->operands.begin(), f->node_->operands.end(), add);
            else
                add(*f);
        }
        if (constant == 0.0)
            return 0.0;
        if (out.empty())
            return constant;
        if (constant != 1.0 && constant != -1.0)
            out.insert(out.begin(), constant);
        Expression p = out.size() == 1 ? out.front() : make(Kind::Product, std::move(out));
        return constant == -1.0 ? negation(p) : p;
    }

    Expression Expression::Node::quotient(const Expression &numerator, const Expression &denominator)
    {
        if (numerator.isConstant() && denominator.isConstant())
            return numerator.value_ / denominator.value_;
        if (numerator.isConstant() && numerator.value_ == 0.0)
            return 0.0;
        if (denominator.kind() == Kind::Negation || (denominator.isConstant() && denominator.value_ < 0.0))
            return quotient(negation(numerator), negation(denominator));
        if (denominator.isConstant() && denominator.value_ == 1.0)
            return numerator;
        return make(Kind::Quotient, {numerator, denominator});
    }

    Expression Expression::Node::power(const Expression &base, int exponent)
    {
        if (exponent == INT_MIN)
            throw std::invalid_argument("pow: exponent INT_MIN is not supported");
        if (exponent == 0)
            return 1.0;
        if (exponent == 1)
            return base;
        if (base.isConstant())
            return exponent > 0 ? integerPower(base.value_, exponent) : 1.0 / integerPower(base.value_, -exponent);
        if (exponent < 0)
            return quotient(1.0, power(base, -exponent));
        if (base.kind() == Kind::Power)
        {
            const long long merged = static_cast<long long>(base.node_->index) * exponent;
            if (merged <= INT_MAX)
                return power(base.node_->operands.front(), static_cast<int>(merged));
        }
        return make(Kind::Power, {base}, exponent);
    }

    Expression Expression::Node::negation(const Expression &operand)
    {
        switch (operand.kind())
        {
            case Kind::Constant:
                return -operand.value_;
            case Kind::Negation:
                return operand.node_->operands.front();
            case Kind::Quotient:
                return quotient(negation(operand.node_->operands[0]), operand.node_->operands[1]);
            case Kind::Product:
            {
                std::vector<Expression> factors = operand.node_->operands;
                if (factors.front().isConstant() || factors.front().kind() == Kind::Quotient)
                {
                    factors.front() = negation(factors.front());
                    return product(factors);
                }
                break;
            }
            default:
                break;
        }
        return make(Kind::Negation, {operand});
    }

    Expression Expression::Node::function(Kind kind, const Expression &argument)
    {
        if (argument.isConstant())
            return applyFunction(kind, argument.value_);
        return make(kind, {argument});
    }

    Expression Expression::Node::differentiate(const Expression &e, int variable, Cache &cache)
    {
        if (!e.dependsOn(variable))
            return 0.0;
        const auto cached = cache.find(e.node_.get());
        if (cached != cache.end())
            return cached->second;

        const auto d = [&](const Expression &op) { return differentiate(op, variable, cache); };
        const auto &ops = e.node_->operands;
        Expression result;
        switch (e.node_->kind)
        {
            case Kind::Constant:
                break;
            case Kind::Variable:
                result = 1.0;
                break;
            case Kind::Sum:
            {
                std::vector<Expression> terms;
                for (const auto &op : ops)
                    if (op.dependsOn(variable))
                        terms.push_back(d(op));
                result = sum(terms);
                break;
            }
            case Kind::Product:
            {
                std::vector<Expression> terms;
                for (std::size_t i = 0; i < ops.size(); ++i)
                {
                    if (!ops[i].dependsOn(variable))
                        continue;
                    std::vector<Expression> factors = ops;
                    factors[i] = d(ops[i]);
                    terms.push_back(product(factors));
                }
                result = sum(terms);
                break;
            }
            case Kind::Quotient:
            {
                const Expression &num = ops[0];
                const Expression &den = ops[1];
                if (!den.dependsOn(variable))
                    result = quotient(d(num), den);
                else
                    result = quotient(sum({product({d(num), den}), negation(product({num, d(den)}))}),
                                      power(den, 2));
                break;
            }
            case Kind::Power:
            {
                const int n = e.node_->index;
                result = product({static_cast<double>(n), power(ops[0], n - 1), d(ops[0])});
                break;
            }
            case Kind::Negation:
                result = negation(d(ops[0]));
                break;
            case Kind::Sin:
                result = product({function(Kind::Cos, ops[0]), d(ops[0])});
                break;
            case Kind::Cos:
                result = negation(product({function(Kind::Sin, ops[0]), d(ops[0])}));
                break;
            case Kind::Sqrt:
                result = quotient(product({0.5, d(ops[0])}), e);
                break;
        }
        cache.emplace(e.node_.get(), result);
        return result;
    }

    Expression Expression::Node::substitute(const Expression &e, const std::vector<Expression> &values, Cache &cache)
    {
        if (e.isConstant())
            return e;
        const auto cached = cache.find(e.node_.get());
        if (cached != cache.end())
            return cached->second;

        const auto &ops = e.node_->operands;
        std::vector<Expression> args;
        args.reserve(ops.size());
        for (const auto &op : ops)
            args.push_back(substitute(op, values, cache));
        Expression result;
        switch (e.node_->kind)
        {
            case Kind::Constant:
                break;
            case Kind::Variable:
                result = values.at(static_cast<std::size_t>(e.node_->index));
                break;
            case Kind::Sum:
                result = sum(args);
                break;
            case Kind::Product:
                result = product(args);
                break;
            case Kind::Quotient:
                result = quotient(args[0], args[1]);
                break;
            case Kind::Power:
                result = power(args[0], e.node_->index);
                break;
            case Kind::Negation:
                result = negation(args[0]);
                break;
            case Kind::Sin:
            case Kind::Cos:
            case Kind::Sqrt:
                result = function(e.node_->kind, args[0]);
                break;
        }
        cache.emplace(e.node_.get(), result);
        return result;
    }

    Expression::Expression(double value) : value_(value)
    {
    }

    Expression::Expression(std::shared_ptr<const Node> node) : node_(std::move(node))
    {
    }

    Expression Expression::variable(int index)
    {
        if (index < 0)
            throw std::invalid_argument("Expression::variable: negative index " + std::to_string(index));
        return Node::make(Kind::Variable, {}, index);
    }

    Expression::Kind Expression::kind() const
    {
        return node_ ? node_->kind : Kind::Constant;
    }

    bool Expression::isConstant() const
    {
        return !node_;
    }

    double Expression::constantValue() const
    {
        assert(isConstant());
        return value_;
    }

    int Expression::variableIndex() const
    {
        assert(kind() == Kind::Variable);
        return node_->index;
    }

    const std::vector<Expression> &Expression::operands() const
    {
        static const std::vector<Expression> none;
        return node_ ? node_->operands : none;
    }

    int Expression::exponent() const
    {
        assert(kind() == Kind::Power);
        return node_->index;
    }

    double Expression::evaluate(const double *x) const
    {
        if (!node_)
            return value_;
        const auto &ops = node_->operands;
        double result = 0.0;
        switch (node_->kind)
        {
            case Kind::Constant:
                break;
            case Kind::Variable:
                result = x[node_->index];
                break;
            case Kind::Sum:
                for (const auto &op : ops)
                    result += op.evaluate(x);
                break;
            case Kind::Product:
                result = 1.0;
                for (const auto &op : ops)
                    result *= op.evaluate(x);
                break;
            case Kind::Quotient:
                result = ops[0].evaluate(x) / ops[1].evaluate(x);
                break;
            case Kind::Power:
                result = integerPower(ops[0].evaluate(x), node_->index);
                break;
            case Kind::Negation:
                result = -ops[0].evaluate(x);
                break;
            case Kind::Sin:
            case Kind::Cos:
            case Kind::Sqrt:
                result = applyFunction(node_->kind, ops[0].evaluate(x));
                break;
        }
        return result;
    }

    double Expression::evaluate(const Eigen::Ref<const Eigen::VectorXd> &x) const
    {
        if (node_ && node_->variables.back() >= x.size())
            throw std::out_of_range("Expression::evaluate: variable index " +
                                    std::to_string(node_->variables.back()) + " out of range for a vector of size " +
                                    std::to_string(x.size()));
        return evaluate(x.data());
    }

    Expression Expression::derivative(int variable) const
    {
        Node::Cache cache;
        return Node::differentiate(*this, variable, cache);
    }

    Expression Expression::substitute(const std::vector<Expression> &values) const
    {
        Node::Cache cache;
        return Node::substitute(*this, values, cache);
    }

    std::vector<int> Expression::variables() const
    {
        return node_ ? node_->variables : std::vector<int>();
    }

    bool Expression::dependsOn(int variable) const
    {
        return node_ && std::binary_search(node_->variables.begin(), node_->variables.end(), variable);
    }

    std::string Expression::toString(const std::vector<std::string> &names) const
    {
        std::string out;
        write(*this, 1, names, out);
        return out;
    }

    int Expression::polynomialDegree() const
    {
        return static_cast<int>(degree(*this));
    }

    Expression &Expression::operator+=(const Expression &other)
    {
        return *this = *this + other;
    }

    Expression &Expression::operator-=(const Expression &other)
    {
        return *this = *this - other;
    }

    Expression &Expression::operator*=(const Expression &other)
    {
        return *this = *this * other;
    }

    Expression operator+(const Expression &a, const Expression &b)
    {
        return Expression::Node::sum({a, b});
    }

    Expression operator-(const Expression &a, const Expression &b)
    {
        return a + (-b);
    }

    Expression operator-(const Expression &a)
    {
        return Expression::Node::negation(a);
    }

    Expression operator*(const Expression &a, const Expression &b)
    {
        return Expression::Node::product({a, b});
    }

    Expression operator/(const Expression &a, const Expression &b)
    {
        return Expression::Node::quotient(a, b);
    }

    Expression pow(const Expression &base, int exponent)
    {
        return Expression::Node::power(base, exponent);
    }

    Expression sin(const Expression &argument)
    {
        return Expression::Node::function(Expression::Kind::Sin, argument);
    }

    Expression cos(const Expression &argument)
    {
        return Expression::Node::function(Expression::Kind::Cos, argument);
    }

    Expression sqrt(const Expression &argument)
    {
        return Expression::Node::function(Expression::Kind::Sqrt, argument);
    }
}  // namespace singularis::solver
