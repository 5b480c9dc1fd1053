#include <cmath>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "singularis/solver/IntervalArithmetic.h"
#include "singularis/solver/Polynomial.h"
#include "singularis/solver/QuadraticForm.h"

using namespace singularis::solver;
using Kind = AuxiliaryVariable::Kind;

namespace
{
    int count(const QuadraticForm &q, Kind kind)
    {
        int c = 0;
        for (const auto &a : q.auxiliaries())
            c += a.kind == kind ? 1 : 0;
        return c;
    }

    /** Every Λ row from a system equation equals that equation at the extended point, every other
        row vanishes there, and so do the auxiliaries' own relations. */
    void expectCanonicalFormAgrees(const QuadraticForm &q, std::mt19937 &rng, int samples)
    {
        const System &s = q.system();
        const std::size_t n = s.numVariables();
        for (int k = 0; k < samples; ++k)
        {
            std::vector<double> x(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                const Interval r = s.variable(static_cast<int>(i)).range;
                x[i] = std::uniform_real_distribution<double>(r.lo, r.hi)(rng);
            }
            const std::vector<double> e = q.extend(x.data());
            ASSERT_EQ(e.size(), q.numVariables());
            for (std::size_t r = 0; r < q.equations().size(); ++r)
            {
                const double lambda = q.equations()[r].evaluate(e.data());
                const int origin = q.equationOrigins()[r];
                const double expected = origin >= 0 ? s.equations()[static_cast<std::size_t>(origin)].function.evaluate(x.data()) : 0.0;
                EXPECT_NEAR(lambda, expected, 1e-11 * (1.0 + std::abs(expected))) << "row " << r;
            }
            for (std::size_t r = 0; r < q.inequalities().size(); ++r)
                EXPECT_NEAR(q.inequalities()[r].evaluate(e.data()), s.inequalities()[r].function.evaluate(x.data()), 1e-11);
            for (std::size_t k2 = 0; k2 < q.auxiliaries().size(); ++k2)
            {
                const AuxiliaryVariable &a = q.auxiliaries()[k2];
                const double w = e[n + k2];
                const double u = a.first >= 0 ? e[static_cast<std::size_t>(a.first)] : 0.0;
                switch (a.kind)
                {
                    case Kind::Square:
                        EXPECT_NEAR(w, u * u, 1e-11 * (1.0 + std::abs(w)));
                        break;
                    case Kind::Bilinear:
                        EXPECT_NEAR(w, u * e[static_cast<std::size_t>(a.second)], 1e-11 * (1.0 + std::abs(w)));
                        break;
                    case Kind::Sin:
                        EXPECT_NEAR(w, std::sin(u), 1e-14);
                        break;
                    case Kind::Cos:
                        EXPECT_NEAR(w, std::cos(u), 1e-14);
                        break;
                    case Kind::Sqrt:
                        EXPECT_NEAR(w, std::sqrt(u), 1e-14);
                        break;
                    case Kind::Reciprocal:
                        EXPECT_NEAR(w * u, 1.0, 1e-12);
                        break;
                    case Kind::Linear:
                        break;
                }
                // The initial bounds enclose the auxiliary at every point of the box.
                EXPECT_TRUE(q.initialBox()[n + k2].contains(w)) << a.name;
            }
        }
    }
}

TEST(Polynomial, ExpandsProductsAndPowers)
{
    const Polynomial x = Polynomial::variable(0);
    const Polynomial y = Polynomial::variable(1);
    const Polynomial p = pow(x + y, 3) - x * x * x;  // 3x²y + 3xy² + y³
    EXPECT_EQ(p.degree(), 3);
    EXPECT_EQ(p.terms().size(), 3U);
    EXPECT_DOUBLE_EQ(p.coefficient({0, 0, 1}), 3.0);
    EXPECT_DOUBLE_EQ(p.coefficient({0, 1, 1}), 3.0);
    EXPECT_DOUBLE_EQ(p.coefficient({1, 1, 1}), 1.0);
    EXPECT_DOUBLE_EQ(p.coefficient({0, 0, 0}), 0.0);
    const double point[2] = {0.7, -1.3};
    EXPECT_NEAR(p.evaluate(point), std::pow(0.7 - 1.3, 3) - std::pow(0.7, 3), 1e-14);
    EXPECT_NEAR(p.toExpression().evaluate(point), p.evaluate(point), 1e-14);
    EXPECT_TRUE((x - x).isZero());
}

TEST(QuadraticForm, QuadraticEquationsGetSquaresAndBilinearTerms)
{
    // (3.18)–(3.20): a circle and a hyperbola share x².
    System s;
    const Expression x = Expression::variable(s.addVariable("x", {-1, 2}));
    const Expression y = Expression::variable(s.addVariable("y", {-3, 1}));
    s.addEquation(x * x + y * y - 1.0);
    s.addEquation(x * y + 2.0 * x * x - 0.5 * y + 1.0);
    const QuadraticForm q(s);
    EXPECT_EQ(q.numVariables(), 5U);  // x, y, x², y², x·y
    EXPECT_EQ(count(q, Kind::Square), 2);
    EXPECT_EQ(count(q, Kind::Bilinear), 1);
    ASSERT_EQ(q.equations().size(), 2U);
    for (const auto &row : q.equations())
        for (int v : row.variables)
            EXPECT_LT(v, 5);
    // Initial bounds of Sect. 3.3.2.
    const auto index = [&](const std::string &name)
    {
        for (std::size_t i = 0; i < q.numVariables(); ++i)
            if (q.variableNames()[i] == name)
                return i;
        return q.numVariables();
    };
    const Interval x2 = q.initialBox()[index("x^2")];
    EXPECT_EQ(x2.lo, 0.0);
    EXPECT_NEAR(x2.hi, 4.0, 1e-14);
    const Interval xy = q.initialBox()[index("x*y")];
    EXPECT_NEAR(xy.lo, -6.0, 1e-14);
    EXPECT_NEAR(xy.hi, 3.0, 1e-14);
    std::mt19937 rng(7);
    expectCanonicalFormAgrees(q, rng, 50);
}

TEST(QuadraticForm, CubicMonomialsAreSharedAcrossEquations)
{
    // Two equations with the same 3×3 determinant: its six cubic monomials, and the bilinear
    // factors they are built from, get one auxiliary each.
    System one;
    System two;
    std::vector<Expression> a, b;
    for (int i = 0; i < 9; ++i)
    {
        a.push_back(Expression::variable(one.addVariable("m" + std::to_string(i), {-1, 1})));
        b.push_back(Expression::variable(two.addVariable("m" + std::to_string(i), {-1, 1})));
    }
    const auto det = [](const std::vector<Expression> &m)
    {
        return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
    };
    one.addEquation(det(a) - 0.1);
    two.addEquation(det(b) - 0.1);
    two.addEquation(det(b) + b[0] * b[4] * b[8] + 2.0 * b[0] - 0.3);
    const QuadraticForm q1(one);
    const QuadraticForm q2(two);
    EXPECT_EQ(count(q1, Kind::Bilinear), 12);  // 6 cubic monomials, each of a variable and a product
    EXPECT_EQ(q2.auxiliaries().size(), q1.auxiliaries().size());
    for (const auto &aux : q2.auxiliaries())
        EXPECT_TRUE(aux.kind == Kind::Bilinear) << aux.name;
    // Every defining relation is quadratic: the operands of a bilinear term have degree < 3.
    std::mt19937 rng(11);
    expectCanonicalFormAgrees(q2, rng, 30);
}

TEST(QuadraticForm, HigherPowersAreSquaresOfSquares)
{
    // Gerono's lemniscate y⁴ = y² − x²: y⁴ is the square of p = y².
    System s;
    const Expression x = Expression::variable(s.addVariable("x", {-1.5, 1.5}));
    const Expression y = Expression::variable(s.addVariable("y", {-1.5, 1.5}));
    s.addEquation(pow(y, 4) - (y * y - x * x));
    const QuadraticForm q(s);
    EXPECT_EQ(count(q, Kind::Square), 3);  // x², y², (y²)²
    EXPECT_EQ(count(q, Kind::Bilinear), 0);
    const Interval y4 = q.initialBox().back();
    EXPECT_EQ(y4.lo, 0.0);
    EXPECT_NEAR(y4.hi, 5.0625, 1e-12);
    std::mt19937 rng(3);
    expectCanonicalFormAgrees(q, rng, 50);
}

TEST(QuadraticForm, NonPolynomialTermsBecomeAuxiliariesWithImpliedIdentities)
{
    System s;
    const Expression t = Expression::variable(s.addVariable("t", {-3, 3}));
    const Expression u = Expression::variable(s.addVariable("u", {-3, 3}));
    const Expression l = Expression::variable(s.addVariable("l", {1, 2}));
    const Expression v = Expression::variable(s.addVariable("v", {0.5, 4}));
    s.addEquation(l * cos(t - u) + 2.0 * sin(t - u) - 1.0);
    s.addEquation(l * sin(t) + cos(t - u) * sqrt(v * v + 1.0) - u / v);
    s.addInequality(cos(t) + l * l - 1.5);
    const QuadraticForm q(s);
    EXPECT_EQ(count(q, Kind::Sin), 2);     // sin(t − u) shared by both equations, sin(t)
    EXPECT_EQ(count(q, Kind::Cos), 2);     // cos(t − u), cos(t)
    EXPECT_EQ(count(q, Kind::Sqrt), 1);
    EXPECT_EQ(count(q, Kind::Reciprocal), 1);
    EXPECT_EQ(count(q, Kind::Linear), 2);  // t − u and v² + 1
    // Implied identities: sin² + cos² = 1 twice, (√w)² = w, (1/v)·v = 1.
    int implied = 0;
    for (int origin : q.equationOrigins())
        implied += origin < 0 ? 1 : 0;
    EXPECT_EQ(implied, 2 + 4);  // the two Linear definitions and four identities
    ASSERT_EQ(q.inequalities().size(), 1U);
    std::mt19937 rng(5);
    expectCanonicalFormAgrees(q, rng, 100);
}
