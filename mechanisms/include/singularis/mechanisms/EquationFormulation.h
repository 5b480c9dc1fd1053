#pragma once

#include "singularis/mechanisms/Formulation.h"

namespace singularis::mechanisms
{
    /** A mechanism given by its equations (equation form, e.g. (2.18), (3.38)).

        The velocity equation is the differentiated one, L = Φ_q (2.9), with the columns of the
        input variables as L_v, the output variables as L_u and the rest as L_p (Sect. 2.2). Without
        outputs, L_y = Φ_y over every non-input variable. */
    class EquationFormulation final : public Formulation
    {
    public:
        EquationFormulation(std::string name, solver::System system, const std::vector<int> &inputs,
                            const std::vector<int> &outputs);

        Eigen::VectorXd initialGuess(const std::map<std::string, double> &coordinates) const override;
        std::vector<std::pair<std::string, solver::Interval>> generatorCoordinates() const override;
        bool isJointForm() const override
        {
            return false;
        }
    };
}
