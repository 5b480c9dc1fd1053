#include "singularis/solver/Polynomial.h"

#include <algorithm>
#include <iterator>

namespace singularis::solver
{
    Monomial multiply(const Monomial &a, const Monomial &b)
    {
        Monomial m;
        m.reserve(a.size() + b.size());
        std::merge(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(m));
        return m;
    }

    Polynomial::Polynomial(double value)
    {
        if (value != 0.0)
            terms_.emplace(Monomial{}, value);
    }

    Polynomial Polynomial::variable(int index)
    {
        Polynomial p;
        p.terms_.emplace(Monomial{index}, 1.0);
        return p;
    }

    int Polynomial::degree() const
    {
        int d = 0;
        for (const auto &[m, c] : terms_)
            d = std::max(d, static_cast<int>(m.size()));
        return d;
    }

    double Polynomial::constant() const
    {
        return coefficient({});
    }

    double Polynomial::coefficient(const Monomial &m) const
    {
        const auto it = terms_.find(m);
        return it == terms_.end() ? 0.0 : it->second;
    }

    double Polynomial::evaluate(const double *x) const
    {
        double sum = 0.0;
        for (const auto &[m, c] : terms_)
        {
            double term = c;
            for (int i : m)
                term *= x[i];
            sum += term;
        }
        return sum;
    }

    Expression Polynomial::toExpression() const
    {
        Expression sum;
        for (const auto &[m, c] : terms_)
        {
            Expression term = c;
            for (std::size_t k = 0; k < m.size();)
            {
                std::size_t e = k;
                while (e < m.size() && m[e] == m[k])
                    ++e;
                term = term * pow(Expression::variable(m[k]), static_cast<int>(e - k));
                k = e;
            }
            sum = sum + term;
        }
        return sum;
    }

    void Polynomial::addTerm(const Monomial &m, double c)
    {
        if (c == 0.0)
            return;
        const auto [it, inserted] = terms_.emplace(m, c);
        if (!inserted)
        {
            it->second += c;
            if (it->second == 0.0)
                terms_.erase(it);
        }
    }

    Polynomial &Polynomial::operator+=(const Polynomial &other)
    {
        for (const auto &[m, c] : other.terms_)
            addTerm(m, c);
        return *this;
    }

    Polynomial &Polynomial::operator-=(const Polynomial &other)
    {
        for (const auto &[m, c] : other.terms_)
            addTerm(m, -c);
        return *this;
    }

    Polynomial &Polynomial::operator*=(double factor)
    {
        if (factor == 0.0)
            terms_.clear();
        for (auto &[m, c] : terms_)
            c *= factor;
        return *this;
    }

    Polynomial operator+(const Polynomial &a, const Polynomial &b)
    {
        Polynomial r = a;
        return r += b;
    }

    Polynomial operator-(const Polynomial &a, const Polynomial &b)
    {
        Polynomial r = a;
        return r -= b;
    }

    Polynomial operator-(const Polynomial &a)
    {
        Polynomial r = a;
        return r *= -1.0;
    }

    Polynomial operator*(const Polynomial &a, const Polynomial &b)
    {
        Polynomial r;
        for (const auto &[ma, ca] : a.terms())
            for (const auto &[mb, cb] : b.terms())
                r.addTerm(multiply(ma, mb), ca * cb);
        return r;
    }

    Polynomial pow(const Polynomial &base, int exponent)
    {
        Polynomial result = 1.0;
        Polynomial b = base;
        for (auto k = static_cast<unsigned>(exponent); k != 0; k >>= 1)
        {
            if ((k & 1U) != 0)
                result = result * b;
            if (k > 1)
                b = b * b;
        }
        return result;
    }
}
