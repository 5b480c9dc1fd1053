#include "singularis/mechanisms/EquationFormulation.h"

#include <algorithm>

namespace singularis::mechanisms
{
    EquationFormulation::EquationFormulation(std::string name, solver::System system, const std::vector<int> &inputs,
                                             const std::vector<int> &outputs)
    {
        name_ = std::move(name);
        system_ = std::move(system);
        const int n = static_cast<int>(system_.numVariables());
        auto contains = [](const std::vector<int> &v, int i) { return std::find(v.begin(), v.end(), i) != v.end(); };
        for (int i = 0; i < n; ++i)
        {
            NamedCoordinate c;
            c.name = system_.variable(i).name;
            c.value = solver::Expression::variable(i);
            c.isInput = contains(inputs, i);
            c.isOutput = contains(outputs, i);
            coordinates_.push_back(c);
        }

        // L = Φ_q with columns ordered (u, v, p).
        std::vector<int> order = outputs;
        order.insert(order.end(), inputs.begin(), inputs.end());
        for (int i = 0; i < n; ++i)
            if (!contains(inputs, i) && !contains(outputs, i))
                order.push_back(i);
        VelocityEquation &L = velocity_;
        L.rows = static_cast<int>(system_.numEquations());
        L.cols = n;
        for (int c = 0; c < n; ++c)
        {
            L.columnNames.push_back(system_.variable(order[c]).name);
            const std::size_t nu = outputs.size(), nv = inputs.size();
            (c < static_cast<int>(nu) ? L.outputColumns : c < static_cast<int>(nu + nv) ? L.inputColumns : L.passiveColumns)
                .push_back(c);
        }
        for (const auto &equation : system_.equations())
            for (int c = 0; c < n; ++c)
                L.entries.push_back(equation.function.derivative(order[c]));
    }

    Eigen::VectorXd EquationFormulation::initialGuess(const std::map<std::string, double> &coordinates) const
    {
        Eigen::VectorXd q = system_.boxCentre();
        for (const auto &[key, value] : coordinates)
        {
            const int i = system_.variableIndex(key);
            if (i >= 0)
                q[i] = value;
        }
        return q;
    }

    std::vector<std::pair<std::string, solver::Interval>> EquationFormulation::generatorCoordinates() const
    {
        std::vector<std::pair<std::string, solver::Interval>> generators;
        for (const auto &v : system_.variables())
            generators.emplace_back(v.name, v.range);
        return generators;
    }
}
