#pragma once

#include <map>
#include <string>
#include <vector>

#include "singularis/solver/Expression.h"

namespace singularis::solver
{
    /** \brief A monomial x_{i1}·x_{i2}·…·x_{ik}: its variable indices sorted, with repetition
        ({0, 0, 3} is x0²·x3). The empty monomial is the constant 1; its size is the degree. */
    using Monomial = std::vector<int>;

    /** \brief Product of two monomials (merge of the sorted indices). */
    Monomial multiply(const Monomial &a, const Monomial &b);

    /** \brief A sparse real polynomial Σ c_m·m: the monomials with a non-zero coefficient, the
        representation of Sect. 3.3.1 before the quadratic reduction (3.18)–(3.20). */
    class Polynomial
    {
    public:
        /** \brief The zero polynomial. */
        Polynomial() = default;

        /** \brief The constant \e value (implicit, as for Expression). */
        Polynomial(double value);

        /** \brief The polynomial x[\e index]. */
        static Polynomial variable(int index);

        /** \brief Monomials and coefficients, in lexicographic order of the monomials. */
        const std::map<Monomial, double> &terms() const
        {
            return terms_;
        }

        /** \brief Highest degree of a monomial (0 for a constant, including zero). */
        int degree() const;

        /** \brief Coefficient of the empty monomial. */
        double constant() const;

        /** \brief Coefficient of \e m (0 when absent). */
        double coefficient(const Monomial &m) const;

        bool isZero() const
        {
            return terms_.empty();
        }

        /** \brief Value at \e x, indexed by variable index. */
        double evaluate(const double *x) const;

        /** \brief The same polynomial as an Expression (a sum of scaled products and powers). */
        Expression toExpression() const;

        Polynomial &operator+=(const Polynomial &other);
        Polynomial &operator-=(const Polynomial &other);
        Polynomial &operator*=(double factor);

        /** \brief Adds \e c·m (dropping the monomial when its coefficient becomes exactly 0). */
        void addTerm(const Monomial &m, double c);

        bool operator==(const Polynomial &other) const
        {
            return terms_ == other.terms_;
        }
        bool operator<(const Polynomial &other) const
        {
            return terms_ < other.terms_;
        }

    private:
        std::map<Monomial, double> terms_;
    };

    Polynomial operator+(const Polynomial &a, const Polynomial &b);
    Polynomial operator-(const Polynomial &a, const Polynomial &b);
    Polynomial operator-(const Polynomial &a);
    Polynomial operator*(const Polynomial &a, const Polynomial &b);

    /** \brief \e base raised to \e exponent ≥ 0 by repeated squaring. */
    Polynomial pow(const Polynomial &base, int exponent);
}
