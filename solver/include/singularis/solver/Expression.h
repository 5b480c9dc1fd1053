#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace singularis::solver
{
    /** \brief Immutable symbolic expression in real variables x[0], x[1], ...

        An Expression is a cheap-to-copy handle on a shared, immutable node DAG. Every
        construction simplifies: constants are folded (a subexpression without variables is
        always a Constant), sums and products are n-ary and flattened with their constants
        folded into one operand (last in a sum, first in a product), x + 0 = x, x * 1 = x,
        x * 0 = 0, 0 / x = 0, x / 1 = x, x^0 = 1, x^1 = x, (x^a)^b = x^(ab), -(-x) = x.
        Signs move to the left: a product never holds a Negation (the sign goes to its constant
        factor or leading quotient, or a Negation wraps the product), a negated quotient or a
        quotient by a negated denominator negates its numerator, and a Power always has an
        exponent >= 2 (negative exponents become quotients). */
    class Expression
    {
    public:
        /** \brief Node type. Constant and Variable are leaves, Sum and Product have two or
            more operands, Quotient has two (numerator, denominator), the others one. */
        enum class Kind
        {
            Constant,
            Variable,
            Sum,
            Product,
            Quotient,
            Power,
            Negation,
            Sin,
            Cos,
            Sqrt
        };

        /** \brief The constant 0. */
        Expression() = default;

        /** \brief The constant \e value (implicit, so that `e + 1.0` and `2.0 * e` work). */
        Expression(double value);

        /** \brief The variable x[\e index]; throws std::invalid_argument if \e index < 0. */
        static Expression variable(int index);

        /** \brief Node type of the root. */
        Kind kind() const;

        /** \brief True iff the expression is a constant (it depends on no variable). */
        bool isConstant() const;

        /** \brief Value of a constant; only valid when isConstant(). */
        double constantValue() const;

        /** \brief Index of a variable; only valid for Kind::Variable. */
        int variableIndex() const;

        /** \brief Operands of the root (empty for leaves). */
        const std::vector<Expression> &operands() const;

        /** \brief Integer exponent (>= 2) of a power; only valid for Kind::Power. */
        int exponent() const;

        /** \brief Value at \e x, indexed by variable index. A recursive walk that does not
            allocate; a subexpression shared in the DAG is evaluated once per occurrence. */
        double evaluate(const double *x) const;

        /** \brief Value at \e x; throws std::out_of_range if a variable index is >= x.size(). */
        double evaluate(const Eigen::Ref<const Eigen::VectorXd> &x) const;

        /** \brief Simplified symbolic partial derivative with respect to x[\e variable].
            Shared subexpressions are differentiated once. */
        Expression derivative(int variable) const;

        /** \brief The expression with every x[i] replaced by \e values[i], simplified as it is
            rebuilt; a shared subexpression is rebuilt once. Throws std::out_of_range if a
            variable index is >= values.size(). */
        Expression substitute(const std::vector<Expression> &values) const;

        /** \brief Sorted, unique indices of the variables appearing in the expression. */
        std::vector<int> variables() const;

        /** \brief True iff x[\e variable] appears in the expression (binary search). */
        bool dependsOn(int variable) const;

        /** \brief Text that parseExpression() reads back to an expression with the same value,
            naming x[i] as \e names[i]. Non-finite constants are written as (0/0), (1/0) and
            (-1/0). Throws std::out_of_range if a variable has no name. */
        std::string toString(const std::vector<std::string> &names) const;

        /** \brief Total degree if the expression is a polynomial in its variables (sums,
            products, powers and quotients by a constant), else -1. A constant has degree 0. */
        int polynomialDegree() const;

        /** \brief Identity of the shared node (null for constants): equal for copies of one
            expression, so DAG walks can visit each shared node once. */
        const void *id() const
        {
            return node_.get();
        }

        Expression &operator+=(const Expression &other);
        Expression &operator-=(const Expression &other);
        Expression &operator*=(const Expression &other);

    private:
        struct Node;

        explicit Expression(std::shared_ptr<const Node> node);

        /** \brief Null for constants, whose value is then value_. */
        std::shared_ptr<const Node> node_;
        double value_{0.0};

        friend Expression operator+(const Expression &a, const Expression &b);
        friend Expression operator-(const Expression &a);
        friend Expression operator*(const Expression &a, const Expression &b);
        friend Expression operator/(const Expression &a, const Expression &b);
        friend Expression pow(const Expression &base, int exponent);
        friend Expression sin(const Expression &argument);
        friend Expression cos(const Expression &argument);
        friend Expression sqrt(const Expression &argument);
    };

    Expression operator+(const Expression &a, const Expression &b);
    Expression operator-(const Expression &a, const Expression &b);
    Expression operator-(const Expression &a);
    Expression operator*(const Expression &a, const Expression &b);
    Expression operator/(const Expression &a, const Expression &b);

    /** \brief \e base raised to an integer power; a negative exponent gives 1 / base^-exponent.
        Throws std::invalid_argument for INT_MIN. */
    Expression pow(const Expression &base, int exponent);

    Expression sin(const Expression &argument);
    Expression cos(const Expression &argument);

    /** \brief Square root; evaluates to NaN for negative arguments. */
    Expression sqrt(const Expression &argument);
}  // namespace singularis::solver

