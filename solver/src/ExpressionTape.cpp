#include "singularis/solver/ExpressionTape.h"

#include <cmath>
#include <cstring>
#include <map>
#include <tuple>
#include <unordered_map>

namespace singularis::solver
{
    /** Builds the tape: one slot per distinct (operation, operands, constant). */
    class TapeCompiler
    {
    public:
        explicit TapeCompiler(ExpressionTape &tape) : tape_(tape)
        {
        }

        std::int32_t compile(const Expression &e)
        {
            using Op = ExpressionTape::Op;
            if (e.isConstant())
                return emit(Op::Constant, 0, 0, e.constantValue());
            if (const auto it = visited_.find(e.id()); it != visited_.end())
                return it->second;
            const auto &ops = e.operands();
            std::int32_t slot = 0;
            switch (e.kind())
            {
                case Expression::Kind::Constant:
                    break;
                case Expression::Kind::Variable:
                    slot = emit(Op::Variable, e.variableIndex(), 0, 0.0);
                    break;
                case Expression::Kind::Sum:
                {
                    // Terms c·t fold into AddScaled / Scale, so a linear combination costs one
                    // instruction per term.
                    double constantTerm = 0.0;
                    bool started = false;
                    for (const Expression &term : ops)
                    {
                        if (term.isConstant())
                        {
                            constantTerm += term.constantValue();
                            continue;
                        }
                        double scale = 1.0;
                        std::int32_t t = scaledTerm(term, scale);
                        if (!started)
                        {
                            slot = scale == 1.0 ? t : emit(Op::Scale, t, 0, scale);
                            started = true;
                        }
                        else
                            slot = emit(Op::AddScaled, slot, t, scale);
                    }
                    if (constantTerm != 0.0)
                        slot = emit(Op::Add, slot, emit(Op::Constant, 0, 0, constantTerm), 0.0);
                    break;
                }
                case Expression::Kind::Product:
                {
                    double scale = 1.0;
                    bool started = false;
                    for (const Expression &factor : ops)
                    {
                        if (factor.isConstant())
                        {
                            scale *= factor.constantValue();
                            continue;
                        }
                        const std::int32_t f = compile(factor);
                        slot = started ? emit(Op::Multiply, std::min(slot, f), std::max(slot, f), 0.0) : f;
                        started = true;
                    }
                    if (scale != 1.0)
                        slot = emit(Op::Scale, slot, 0, scale);
                    break;
                }
                case Expression::Kind::Quotient:
                    slot = emit(Op::Divide, compile(ops[0]), compile(ops[1]), 0.0);
                    break;
                case Expression::Kind::Power:
                    slot = emit(Op::Power, compile(ops[0]), 0, e.exponent());
                    break;
                case Expression::Kind::Negation:
                    slot = emit(Op::Negate, compile(ops[0]), 0, 0.0);
                    break;
                case Expression::Kind::Sin:
                    slot = emit(Op::Sin, compile(ops[0]), 0, 0.0);
                    break;
                case Expression::Kind::Cos:
                    slot = emit(Op::Cos, compile(ops[0]), 0, 0.0);
                    break;
                case Expression::Kind::Sqrt:
                    slot = emit(Op::Sqrt, compile(ops[0]), 0, 0.0);
                    break;
            }
            visited_.emplace(e.id(), slot);
            return slot;
        }

    private:
        /** A sum term as (slot, scale): c·t for a product with a constant factor. */
        std::int32_t scaledTerm(const Expression &term, double &scale)
        {
            if (term.kind() == Expression::Kind::Product && term.operands().front().isConstant())
            {
                const auto &factors = term.operands();
                scale = factors.front().constantValue();
                if (factors.size() == 2)
                    return compile(factors[1]);
                // Compile the product without its constant: same as the product divided by it.
                std::int32_t slot = compile(factors[1]);
                for (std::size_t i = 2; i < factors.size(); ++i)
                {
                    const std::int32_t f = compile(factors[i]);
                    slot = emit(ExpressionTape::Op::Multiply, std::min(slot, f), std::max(slot, f), 0.0);
                }
                return slot;
            }
            if (term.kind() == Expression::Kind::Negation)
            {
                scale = -1.0;
                return compile(term.operands().front());
            }
            return compile(term);
        }

        std::int32_t emit(ExpressionTape::Op op, std::int32_t a, std::int32_t b, double c)
        {
            const auto key = std::make_tuple(static_cast<int>(op), a, b, c);
            if (const auto it = structural_.find(key); it != structural_.end())
                return it->second;
            const auto slot = static_cast<std::int32_t>(tape_.code_.size());
            tape_.code_.push_back({op, a, b, c});
            structural_.emplace(key, slot);
            return slot;
        }

        ExpressionTape &tape_;
        std::unordered_map<const void *, std::int32_t> visited_;
        std::map<std::tuple<int, std::int32_t, std::int32_t, double>, std::int32_t> structural_;
    };

    ExpressionTape::ExpressionTape(const std::vector<Expression> &outputs)
    {
        TapeCompiler compiler(*this);
        for (const Expression &e : outputs)
            outputs_.push_back(compiler.compile(e));
        slots_ = code_.size();
    }

    void ExpressionTape::evaluate(const double *x, double *out, double *v) const
    {
        const std::size_t n = code_.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            const Instruction &in = code_[i];
            switch (in.op)
            {
                case Op::Constant:
                    v[i] = in.c;
                    break;
                case Op::Variable:
                    v[i] = x[in.a];
                    break;
                case Op::Add:
                    v[i] = v[in.a] + v[in.b];
                    break;
                case Op::Multiply:
                    v[i] = v[in.a] * v[in.b];
                    break;
                case Op::AddScaled:
                    v[i] = v[in.a] + in.c * v[in.b];
                    break;
                case Op::Scale:
                    v[i] = in.c * v[in.a];
                    break;
                case Op::Divide:
                    v[i] = v[in.a] / v[in.b];
                    break;
                case Op::Power:
                {
                    const double base = v[in.a];
                    double r = base;
                    for (int k = 1; k < static_cast<int>(in.c); ++k)
                        r *= base;
                    v[i] = r;
                    break;
                }
                case Op::Negate:
                    v[i] = -v[in.a];
                    break;
                case Op::Sin:
                    v[i] = std::sin(v[in.a]);
                    break;
                case Op::Cos:
                    v[i] = std::cos(v[in.a]);
                    break;
                case Op::Sqrt:
                    v[i] = std::sqrt(v[in.a]);
                    break;
            }
        }
        for (std::size_t k = 0; k < outputs_.size(); ++k)
            out[k] = v[outputs_[k]];
    }
}
