#include "singularis/solver/Expression.h"
#include "singularis/solver/ExpressionParser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

using singularis::solver::Expression;
using singularis::solver::ExpressionError;
using singularis::solver::parseEquation;
using singularis::solver::parseExpression;
using singularis::solver::SymbolResolver;

namespace
{
    const double pi = std::acos(-1.0);

    /** \brief x, y, z, out.x are variables 0..3; L1 = 2.5 and pi = 3 are constants. */
    SymbolResolver resolver()
    {
        return [](const std::string &name) -> std::optional<Expression>
        {
            const std::map<std::string, Expression> symbols{{"x", Expression::variable(0)},
                                                            {"y", Expression::variable(1)},
                                                            {"z", Expression::variable(2)},
                                                            {"out.x", Expression::variable(3)},
                                                            {"L1", 2.5},
                                                            {"pi", 3.0}};
            const auto it = symbols.find(name);
            return it == symbols.end() ? std::nullopt : std::optional<Expression>(it->second);
        };
    }

    const std::vector<std::string> names{"x", "y", "z", "out.x"};

    Expression parse(const std::string &text)
    {
        return parseExpression(text, resolver());
    }

    std::vector<std::vector<double>> samplePoints()
    {
        return {{0.7, -1.3, 2.1, 0.4}, {1.9, 0.4, -0.8, -2.2}, {-1.1, 2.3, 0.6, 1.7}};
    }

    void expectError(const std::string &text, std::size_t column, const std::string &fragment,
                     bool equation = false)
    {
        try
        {
            if (equation)
                parseEquation(text, resolver());
            else
                parseExpression(text, resolver());
            ADD_FAILURE() << "no error for \"" << text << "\"";
        }
        catch (const ExpressionError &e)
        {
            EXPECT_EQ(e.column(), column) << "\"" << text << "\": " << e.what();
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
                << "\"" << text << "\": " << e.what();
        }
    }
}  // namespace

TEST(ExpressionTest, ParsesAndEvaluates)
{
    const double x = 0.7, y = -1.3, z = 2.1, w = 0.4;
    const std::vector<double> point{x, y, z, w};
    const std::vector<std::pair<std::string, double>> cases{
        {"1 + 2 * 3", 7.0},
        {"(1 + 2) * 3", 9.0},
        {"10 - 4 - 3", 3.0},
        {"10 / 4 / 5", 0.5},
        {"2^3^2", 512.0},
        {"-2^2", -4.0},
        {"(-2)^2", 4.0},
        {"2^-1", 0.5},
        {"-x^2", -x * x},
        {"x^2^3", std::pow(x, 8)},
        {"x^-2", 1.0 / (x * x)},
        {"x^(2) * y^(-1)", x * x / y},
        {"+x - -y", x + y},
        {"2 * -x", -2.0 * x},
        {"sin(pi / 6)", 0.5},
        {"cos(0) + sqrt(16)", 5.0},
        {"L1 * x + y", 2.5 * x + y},
        {"out.x * 2 - z", w * 2 - z},
        {".5 + 1e-3 + 2.5E+4", 25000.501},
        {"sqrt(x^2 + y^2) / (1 + z)", std::sqrt(x * x + y * y) / (1 + z)},
        {"sin(x * y) * cos(z) - x / y / z", std::sin(x * y) * std::cos(z) - x / y / z},
        {"(x + y)^3 - 3 * (x - z)^-2", std::pow(x + y, 3) - 3 / std::pow(x - z, 2)},
    };
    for (const auto &[text, expected] : cases)
        EXPECT_NEAR(parse(text).evaluate(point.data()), expected, 1e-12 * std::max(1.0, std::abs(expected))) << text;

    const Expression l1 = parse("L1");
    ASSERT_TRUE(l1.isConstant());
    EXPECT_EQ(l1.constantValue(), 2.5);
    const Expression out = parse("out.x");
    ASSERT_EQ(out.kind(), Expression::Kind::Variable);
    EXPECT_EQ(out.variableIndex(), 3);
    const Expression p = parse("pi");
    ASSERT_TRUE(p.isConstant());
    EXPECT_EQ(p.constantValue(), pi);

    EXPECT_NEAR(parseEquation("x^2 + y^2 = L1^2", resolver()).evaluate(point.data()), x * x + y * y - 6.25, 1e-12);
    EXPECT_EQ(parseEquation("x * y", resolver()).evaluate(point.data()), x * y);
    EXPECT_EQ(parseExpression("2 * 3", nullptr).constantValue(), 6.0);
}

TEST(ExpressionTest, EvaluatesEigenVectors)
{
    const Expression e = parse("x * z");
    Eigen::VectorXd v(3);
    v << 2.0, 5.0, 3.0;
    EXPECT_EQ(e.evaluate(v), 6.0);
    EXPECT_EQ(e.evaluate(v.head(3)), 6.0);
    EXPECT_THROW(e.evaluate(v.head(2)), std::out_of_range);
    EXPECT_EQ(Expression(4.0).evaluate(Eigen::VectorXd()), 4.0);
}

TEST(ExpressionTest, DerivativesMatchFiniteDifferences)
{
    const std::vector<std::string> texts{
        "x * y^2 * sin(z)",
        "(x^2 + 1) / (y - 3)",
        "x^-3 * cos(y * z)",
        "sqrt(x^2 + y^2 + z^2 + out.x^2)",
        "sin(cos(x * y)) / sqrt(1 + z^2)",
        "-(x - y)^3 / (x * z + 2 * out.x + 7)",
        "(x * y + z)^4 - 2 * x^-2 + out.x / 3",
        "cos(x)^2 + sin(x)^2 * y - sqrt(z * z + x * out.x + 5)",
        "1 / sqrt(x * x + 1) - z / x",
        "(x / y) / (z / (x + 4)) * (x - y) * (y - z) * (z - x)",
        "sqrt(sin(x + y)^2 + 1)^-3 * cos(2 * z - x)^3",
    };
    for (const auto &text : texts)
    {
        const Expression e = parse(text);
        for (std::vector<double> point : samplePoints())
        {
            for (int v = 0; v < 4; ++v)
            {
                const double saved = point[v];
                const double h = 1e-5 * std::max(1.0, std::abs(saved));
                point[v] = saved + h;
                const double plus = e.evaluate(point.data());
                point[v] = saved - h;
                const double minus = e.evaluate(point.data());
                point[v] = saved;
                const double numeric = (plus - minus) / (2 * h);
                const double symbolic = e.derivative(v).evaluate(point.data());
                EXPECT_LT(std::abs(symbolic - numeric), 1e-7 * std::max(1.0, std::abs(numeric)))
                    << "d/d" << names[v] << " " << text << " = " << e.derivative(v).toString(names);
                if (!e.dependsOn(v))
                {
                    EXPECT_TRUE(e.derivative(v).isConstant());
                }
            }
        }
        const Expression absent = e.derivative(7);
        ASSERT_TRUE(absent.isConstant());
        EXPECT_EQ(absent.constantValue(), 0.0);
    }
}

TEST(ExpressionTest, DerivativeOfSharedSubexpressions)
{
    Expression e = parse("x");
    for (int i = 0; i < 10; ++i)
        e = sin(e) + e * e / 4.0;
    const Expression d = e.derivative(0);
    const double x = 0.3;
    const double h = 1e-6;
    const double plus = x + h, minus = x - h;
    const double numeric = (e.evaluate(&plus) - e.evaluate(&minus)) / (2 * h);
    EXPECT_LT(std::abs(d.evaluate(&x) - numeric), 1e-6 * std::max(1.0, std::abs(numeric)));
}

TEST(ExpressionTest, ToStringRoundTrips)
{
    std::vector<Expression> expressions{
        parse("x - 3"),
        parse("-x^2 + y * (z - 1)"),
        parse("x / (y * z) - (x / y) / z"),
        parse("-(x + y) * out.x"),
        parse("2 * -x - 0.1 * y + 1e20 * z - pi"),
        parse("(x^2)^3 - (-x)^3 + x^-2"),
        parse("sin(x - y) / -cos(z) - sqrt(x^2 + 1e-300)"),
        parse("1 / (x - 1) - (x * y) / -(z + 1)"),
        Expression(std::numeric_limits<double>::quiet_NaN()) * Expression::variable(0),
        Expression(std::numeric_limits<double>::infinity()) + Expression::variable(1),
        -std::numeric_limits<double>::infinity() * Expression::variable(2),
        Expression(-0.0),
        Expression(1.0 / 3.0),
    };
    const std::size_t original = expressions.size();
    for (std::size_t i = 0; i < original; ++i)
        for (int v = 0; v < 3; ++v)
            expressions.push_back(expressions[i].derivative(v));

    for (const auto &e : expressions)
    {
        const std::string text = e.toString(names);
        const Expression back = parse(text);
        for (const auto &point : samplePoints())
        {
            const double expected = e.evaluate(point.data());
            const double actual = back.evaluate(point.data());
            if (std::isnan(expected))
                EXPECT_TRUE(std::isnan(actual)) << text;
            else
                EXPECT_EQ(actual, expected) << text;
        }
        EXPECT_EQ(back.toString(names), text);
    }

    EXPECT_EQ(parse("x - 3").toString(names), "x - 3");
    EXPECT_EQ(parse("2 * x * y^2").toString(names), "2 * x * y^2");
    EXPECT_EQ(parse("x / (y * z)").toString(names), "x / (y * z)");
    EXPECT_EQ(parse("-x^2").toString(names), "-x^2");
    EXPECT_EQ(parse("out.x - 2 * y").toString(names), "out.x - 2 * y");
    EXPECT_THROW(Expression::variable(4).toString(names), std::out_of_range);
}

TEST(ExpressionTest, PolynomialDegree)
{
    EXPECT_EQ(parse("x * y^2 + 3").polynomialDegree(), 3);
    EXPECT_EQ(parse("x / 2").polynomialDegree(), 1);
    EXPECT_EQ(parse("1 / x").polynomialDegree(), -1);
    EXPECT_EQ(parse("sin(x)").polynomialDegree(), -1);
    EXPECT_EQ(parse("5").polynomialDegree(), 0);
    EXPECT_EQ(parse("(x + y)^3 * z - x").polynomialDegree(), 4);
    EXPECT_EQ(parse("-(x * y) / L1").polynomialDegree(), 2);
    EXPECT_EQ(parse("x^-2").polynomialDegree(), -1);
    EXPECT_EQ(parse("x + sqrt(y)").polynomialDegree(), -1);
    EXPECT_EQ(parse("sin(pi) * x").polynomialDegree(), 1);
}

TEST(ExpressionTest, Simplifies)
{
    const Expression x = Expression::variable(0);
    const Expression y = Expression::variable(1);

    const Expression c = parse("2 * pi + sqrt(2) - sin(1) ^ 2");
    ASSERT_TRUE(c.isConstant());
    EXPECT_EQ(c.derivative(0).isConstant(), true);
    EXPECT_EQ(c.derivative(0).constantValue(), 0.0);

    EXPECT_TRUE((x * 0.0).isConstant());
    EXPECT_EQ((x * 0.0).constantValue(), 0.0);
    EXPECT_TRUE((0.0 / x).isConstant());
    EXPECT_EQ((x + 0.0).kind(), Expression::Kind::Variable);
    EXPECT_EQ((1.0 * x).kind(), Expression::Kind::Variable);
    EXPECT_EQ((x / 1.0).kind(), Expression::Kind::Variable);
    EXPECT_EQ(pow(x, 1).kind(), Expression::Kind::Variable);
    EXPECT_EQ(pow(x, 0).constantValue(), 1.0);
    EXPECT_EQ((-(-x)).kind(), Expression::Kind::Variable);
    EXPECT_EQ((-Expression(3.0)).constantValue(), -3.0);
    EXPECT_EQ(parse("2 * 3 + sin(0)").constantValue(), 6.0);
    EXPECT_EQ(pow(x, -2).kind(), Expression::Kind::Quotient);
    EXPECT_EQ((x * -y).kind(), Expression::Kind::Negation);

    const Expression sum = parse("(x + y) + (z + 1) + 2");
    ASSERT_EQ(sum.kind(), Expression::Kind::Sum);
    ASSERT_EQ(sum.operands().size(), 4U);
    EXPECT_EQ(sum.operands().back().constantValue(), 3.0);

    const Expression product = parse("x * 2 * (y * 3)");
    ASSERT_EQ(product.kind(), Expression::Kind::Product);
    ASSERT_EQ(product.operands().size(), 3U);
    EXPECT_EQ(product.operands().front().constantValue(), 6.0);

    const Expression power = parse("x^3");
    ASSERT_EQ(power.kind(), Expression::Kind::Power);
    EXPECT_EQ(power.exponent(), 3);
    EXPECT_EQ(power.derivative(0).toString(names), "3 * x^2");
    EXPECT_EQ(parse("x * y + 7").derivative(0).toString(names), "y");
    EXPECT_EQ(parse("sin(x) + y").derivative(0).toString(names), "cos(x)");

    const Expression e = parse("x * z + sin(out.x)");
    EXPECT_EQ(e.variables(), (std::vector<int>{0, 2, 3}));
    EXPECT_TRUE(e.dependsOn(2));
    EXPECT_FALSE(e.dependsOn(1));
    EXPECT_TRUE(Expression().isConstant());
    EXPECT_EQ(Expression().constantValue(), 0.0);
    EXPECT_TRUE(Expression(1.0).variables().empty());

    Expression acc = x;
    acc += 1.0;
    acc *= y;
    acc -= y;
    const double point[] = {3.0, 2.0};
    EXPECT_EQ(acc.evaluate(point), 6.0);
    EXPECT_THROW(Expression::variable(-1), std::invalid_argument);
}

TEST(ExpressionTest, ReportsErrorsWithColumns)
{
    expectError("", 0, "empty expression");
    expectError("   ", 3, "empty expression");
    expectError("x + ", 4, "expected an expression after '+'");
    expectError("3 * (x + )", 9, "expected an expression after '+'");
    expectError("(x + y", 6, "unbalanced parenthesis: expected ')'");
    expectError("sin(x", 5, "unbalanced parenthesis: expected ')'");
    expectError("2*sin(x", 7, "the '(' that is character 6 of the expression");
    expectError("x)", 1, "unbalanced parenthesis");
    expectError("x * L3", 4, "unknown symbol 'L3'");
    expectError("x # y", 2, "unexpected character '#'");
    expectError("foo(x)", 0, "unknown function 'foo'");
    expectError("2 * pi(x)", 4, "unknown function 'pi'");
    expectError("sin x", 4, "expected '(' after 'sin'");
    expectError("sin(x, y)", 5, "'sin' takes exactly one argument");
    expectError("2x", 1, "implicit multiplication is not allowed");
    expectError("(x + 1)(y)", 7, "implicit multiplication is not allowed");
    expectError("x^y", 2, "exponent must be an integer");
    expectError("x^1.5", 2, "exponent must be an integer");
    expectError("x^(1 + 1)", 5, "exponent must be an integer");
    expectError("x^", 2, "expected an integer exponent after '^'");
    expectError("x^2^-1", 3, "exponent must be an integer");
    expectError("x^3^4^5", 3, "exponent out of range");
    expectError("x + 1e999", 4, "number out of range");
    expectError("1e+", 0, "expected digits in the exponent");
    expectError("x = y", 2, "'=' is only allowed in an equation");
    expectError("x = y = z", 6, "more than one '=' in an equation", true);
    expectError("x = ", 4, "expected an expression after '='", true);
    expectError("= x", 0, "expected an expression before '='", true);
    expectError(std::string(300, '(') + "x" + std::string(300, ')'), 256, "nested too deeply");
}
