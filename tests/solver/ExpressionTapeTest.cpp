#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "singularis/solver/ExpressionParser.h"
#include "singularis/solver/ExpressionTape.h"

using namespace singularis::solver;

namespace
{
    Expression parse(const std::string &text)
    {
        return parseExpression(text, [](const std::string &n) -> std::optional<Expression> {
            if (n.size() == 2 && n[0] == 'x')
                return Expression::variable(n[1] - '0');
            return std::nullopt;
        });
    }
}

TEST(ExpressionTape, EvaluatesLikeTheExpressionsThemselves)
{
    const std::vector<Expression> outputs = {
        parse("3*x0*x1 - 2*x2 + 5"),
        parse("sin(x0^2 + x1) / (1 + cos(x2)^2) - sqrt(x3^2 + 1)"),
        parse("-(x0 - x1)^3 + x3/4 - 7"),
        parse("x0*x1*x2*x3 - 0.5*x1*x2 + x2^5"),
        Expression(2.5),
        parse("x1"),
    };
    const ExpressionTape tape(outputs);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    std::vector<double> scratch(tape.scratchSize()), out(outputs.size());
    for (int trial = 0; trial < 100; ++trial)
    {
        const double x[4] = {u(rng), u(rng), u(rng), u(rng)};
        tape.evaluate(x, out.data(), scratch.data());
        for (std::size_t k = 0; k < outputs.size(); ++k)
            EXPECT_NEAR(out[k], outputs[k].evaluate(x), 1e-12 * (1.0 + std::abs(out[k]))) << k;
    }
}

TEST(ExpressionTape, ComputesSharedAndRepeatedSubexpressionsOnce)
{
    // The same product built twice, separately, and a derivative that reuses its factors.
    const Expression a = parse("sin(x0*x1 + x2)");
    const Expression b = parse("sin(x0*x1 + x2)");
    const ExpressionTape twice({a + 1.0, b * 2.0});
    const ExpressionTape once({a + 1.0});
    // The second output only adds a scaling: the sine and its argument are not compiled again.
    EXPECT_EQ(twice.instructionCount(), once.instructionCount() + 1);
}
