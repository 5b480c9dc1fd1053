#pragma once

#include <cstdint>
#include <vector>

#include "singularis/solver/Expression.h"

namespace singularis::solver
{
    /** Many expressions compiled into one flat instruction list, for fast repeated evaluation.

        Subexpressions shared in the DAG, and structurally identical ones built separately (the
        joint positions that recur in every twist of a loop, the factors of symbolic
        derivatives), are computed once per evaluation. Evaluation writes into a caller-provided
        scratch buffer (scratchSize() doubles), so it allocates nothing and one tape can be used
        by several threads, each with its own scratch. */
    class ExpressionTape
    {
    public:
        ExpressionTape() = default;
        explicit ExpressionTape(const std::vector<Expression> &outputs);

        std::size_t outputCount() const
        {
            return outputs_.size();
        }
        std::size_t scratchSize() const
        {
            return slots_;
        }
        std::size_t instructionCount() const
        {
            return code_.size();
        }

        /** out[i] = outputs[i](x). */
        void evaluate(const double *x, double *out, double *scratch) const;

    private:
        enum class Op : std::uint8_t
        {
            Constant,  ///< c
            Variable,  ///< x[a]
            Add,
            Multiply,
            AddScaled,  ///< a + c·b
            Scale,      ///< c·a
            Divide,
            Power,
            Negate,
            Sin,
            Cos,
            Sqrt
        };
        struct Instruction
        {
            Op op;
            std::int32_t a;  ///< operand slots (or the variable index)
            std::int32_t b;
            double c;        ///< constant, scale factor or exponent
        };

        friend class TapeCompiler;

        std::vector<Instruction> code_;
        std::vector<std::int32_t> outputs_;  ///< slot of each output
        std::size_t slots_ = 0;
    };
}
