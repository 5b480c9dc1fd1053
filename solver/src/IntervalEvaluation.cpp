#include "singularis/solver/IntervalEvaluation.h"

#include <stdexcept>
#include <string>

#include "singularis/solver/IntervalArithmetic.h"

namespace singularis::solver
{
    namespace
    {
        Interval evaluate(const Expression &e, const Box &box)
        {
            const auto &ops = e.operands();
            switch (e.kind())
            {
                case Expression::Kind::Constant:
                    return {e.constantValue(), e.constantValue()};
                case Expression::Kind::Variable:
                    return box[static_cast<std::size_t>(e.variableIndex())];
                case Expression::Kind::Sum:
                {
                    Interval r = evaluate(ops.front(), box);
                    for (std::size_t i = 1; i < ops.size(); ++i)
                        r = r + evaluate(ops[i], box);
                    return r;
                }
                case Expression::Kind::Product:
                {
                    Interval r = evaluate(ops.front(), box);
                    for (std::size_t i = 1; i < ops.size(); ++i)
                        r = r * evaluate(ops[i], box);
                    return r;
                }
                case Expression::Kind::Quotient:
                    return evaluate(ops[0], box) / evaluate(ops[1], box);
                case Expression::Kind::Power:
                    return pow(evaluate(ops[0], box), e.exponent());
                case Expression::Kind::Negation:
                    return -evaluate(ops[0], box);
                case Expression::Kind::Sin:
                    return sin(evaluate(ops[0], box));
                case Expression::Kind::Cos:
                    return cos(evaluate(ops[0], box));
                case Expression::Kind::Sqrt:
                    return sqrt(evaluate(ops[0], box));
            }
            return entireInterval();
        }
    }  // namespace

    Interval evaluateInterval(const Expression &e, const Box &box)
    {
        const std::vector<int> variables = e.variables();
        if (!variables.empty() && static_cast<std::size_t>(variables.back()) >= box.size())
            throw std::out_of_range("evaluateInterval: variable index " + std::to_string(variables.back()) +
                                    " out of range for a box of dimension " + std::to_string(box.size()));
        return evaluate(e, box);
    }
}
