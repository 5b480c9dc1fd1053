#include "singularis/planners/PlannerSettings.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace singularis::planners
{
    ompl::base::PlannerTerminationCondition timeLimitCondition(double seconds)
    {
        if (std::isinf(seconds))
            return ompl::base::plannerNonTerminatingCondition();
        return ompl::base::timedPlannerTerminationCondition(seconds);
    }

    double readPositive(const mechanisms::YamlReader &in, const YAML::Node &node, const std::string &what)
    {
        const double v = in.number(node, what);
        if (!(v > 0.0))
            in.fail(node, "expected " + what + " as a positive number");
        return v;
    }

    void readPlannerSettings(const mechanisms::YamlReader &in, const YAML::Node &planning, PlannerSettings &settings)
    {
        if (const YAML::Node n = planning["planner"])
        {
            settings.planner = in.string(n, "'planner'");
            settings.plannerLine = n.Mark().line + 1;
            settings.plannerColumn = n.Mark().column + 1;
        }
        if (const YAML::Node n = planning["time_limit"])
        {
            // YAML's infinity, as --time-limit inf: no limit.
            settings.timeLimit = in.positiveInfinity(n) ? std::numeric_limits<double>::infinity()
                                                        : readPositive(in, n, "'time_limit' (seconds, or .inf)");
        }
        if (const YAML::Node n = planning["r"])
            settings.radius = readPositive(in, n, "'r'");
        if (const YAML::Node n = planning["epsilon"])
            settings.epsilon = readPositive(in, n, "'epsilon'");
        if (const YAML::Node n = planning["alpha"])
        {
            settings.alpha = readPositive(in, n, "'alpha' (radians)");
            if (!(settings.alpha < M_PI / 2.0))
                in.fail(n, "expected 'alpha' below pi/2");
        }
        if (const YAML::Node n = planning["delta"])
            settings.delta = readPositive(in, n, "'delta'");
        if (const YAML::Node n = planning["max_charts"])
        {
            const long charts = in.integer(n, "'max_charts'");
            if (charts < 2 || charts > 100000000)
                in.fail(n, "expected 'max_charts' between 2 and 100000000");
            settings.maxCharts = static_cast<unsigned>(charts);
        }
        if (const YAML::Node n = planning["full_atlas"])
            settings.fullAtlas = in.boolean(n, "'full_atlas'");
        if (const YAML::Node n = planning["space"])
        {
            settings.space = in.string(n, "'space'");
            if (settings.space != "atlas" && settings.space != "projected" && settings.space != "tangent_bundle")
                in.fail(n, "unknown space '" + settings.space + "' (expected atlas, projected or tangent_bundle)");
        }
        if (const YAML::Node n = planning["parameters"])
        {
            in.map(n, "'parameters' (planner parameter: value)");
            for (const auto &kv : n)
            {
                const std::string name = in.identifier(kv.first, "a planner parameter name");
                if (planning[name])
                    in.fail(kv.first, "'" + name + "' is given both in 'planning' and in 'parameters'");
                if (!kv.second.IsScalar())
                    in.fail(kv.second, "expected the value of planner parameter '" + name + "' as a scalar");
                settings.parameters.push_back({name, kv.second.Scalar(), kv.second.Mark().line + 1, kv.second.Mark().column + 1,
                                               kv.first.Mark().line + 1, kv.first.Mark().column + 1});
            }
        }
    }

    std::vector<std::string> readPlot(const mechanisms::YamlReader &in, const YAML::Node &node, const std::string &noun,
                                      const std::function<bool(const std::string &)> &known, const std::string &which)
    {
        in.sequence(node, "'plot' (two " + noun + "s)");
        if (node.size() != 2)
            in.fail(node, "expected 'plot' as a list of two " + noun + "s");
        std::vector<std::string> names;
        for (const auto &item : node)
        {
            const std::string name = in.string(item, "a " + noun);
            if (!known(name))
                in.fail(item, "'plot' names '" + name + "', which is not " + which);
            if (std::find(names.begin(), names.end(), name) != names.end())
                in.fail(item, "'plot' names '" + name + "' twice: it needs two different " + noun + "s");
            names.push_back(name);
        }
        return names;
    }
}
