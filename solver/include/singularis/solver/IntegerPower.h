#pragma once

namespace singularis::solver
{
    /** \brief b^n for n ≥ 0 by repeated squaring (at most 2·log2(n) products, as std::pow's
        integer case but without its libm call): the point value of Expression's Power and the
        endpoint values that interval pow rounds outwards. */
    inline double integerPower(double b, int n)
    {
        double result = 1.0;
        for (auto k = static_cast<unsigned>(n); k != 0; k >>= 1)
        {
            if ((k & 1U) != 0)
                result *= b;
            b *= b;
        }
        return result;
    }
}
