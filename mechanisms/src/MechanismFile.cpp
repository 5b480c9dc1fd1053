#include "singularis/mechanisms/MechanismFile.h"

#include <cmath>
#include <cstdlib>
#include <queue>
#include <set>
#include <sstream>

#include <boost/algorithm/string/classification.hpp>
#include <boost/algorithm/string/split.hpp>
#include <boost/algorithm/string/trim.hpp>

#include "singularis/mechanisms/EquationFormulation.h"
#include "singularis/mechanisms/InputError.h"
#include "singularis/mechanisms/JointFormulation.h"
#include "singularis/mechanisms/Mechanism.h"
#include "singularis/mechanisms/YamlReader.h"
#include "singularis/solver/ExpressionParser.h"

namespace singularis::mechanisms
{
    namespace
    {
        std::shared_ptr<Formulation> readEquationForm(const YamlReader &in, const YAML::Node &root)
        {
            solver::System system;
            std::map<std::string, int> variables;
            const YAML::Node vars = in.require(root, "variables", "an equation-form mechanism");
            in.map(vars, "'variables' (name: [lo, hi])");
            for (const auto &kv : vars)
            {
                const std::string name = in.identifier(kv.first, "a variable name");
                if (variables.count(name))
                    in.fail(kv.first, "variable '" + name + "' is defined twice");
                if (in.constants().count(name))
                    in.fail(kv.first, "'" + name + "' is both a constant and a variable");
                variables[name] = system.addVariable(name, in.range(kv.second, "the range of variable '" + name + "'"));
            }
            const YAML::Node equations = in.require(root, "equations", "an equation-form mechanism");
            in.sequence(equations, "'equations'");
            if (equations.size() == 0)
                in.fail(equations, "expected at least one equation");
            for (std::size_t i = 0; i < equations.size(); ++i)
            {
                const std::string text = in.string(equations[i], "an equation \"lhs = rhs\" or \"expr\"");
                system.addEquation(in.expression(equations[i], text, variables, "equation " + std::to_string(i + 1), true),
                                   "equation " + std::to_string(i + 1));
            }
            auto readNames = [&](const char *key, std::vector<int> &out) {
                const YAML::Node list = root[key];
                if (!list)
                    return;
                in.sequence(list, std::string("'") + key + "'");
                for (const auto &item : list)
                {
                    const std::string name = in.string(item, "a variable name");
                    const auto v = variables.find(name);
                    if (v == variables.end())
                        in.fail(item, std::string("'") + key + "' lists '" + name + "', which is not a variable");
                    if (std::find(out.begin(), out.end(), v->second) != out.end())
                        in.fail(item, "'" + name + "' is listed twice");
                    out.push_back(v->second);
                }
            };
            std::vector<int> inputs, outputs, auxiliary;
            readNames("inputs", inputs);
            readNames("outputs", outputs);
            readNames("auxiliary", auxiliary);
            for (int i : auxiliary)
            {
                if (std::find(inputs.begin(), inputs.end(), i) != inputs.end() ||
                    std::find(outputs.begin(), outputs.end(), i) != outputs.end())
                    in.fail(root["auxiliary"], "'" + system.variable(i).name + "' is an input or an output, so it cannot be auxiliary");
                system.setAuxiliary(i);
            }
            if (auxiliary.size() == system.numVariables())
                in.fail(root["auxiliary"], "expected at least one variable that is not auxiliary (the box size is measured over those)");
            for (int i : inputs)
                if (std::find(outputs.begin(), outputs.end(), i) != outputs.end())
                    in.fail(root["outputs"], "'" + system.variable(i).name + "' cannot be both an input and an output");
            return std::make_shared<EquationFormulation>(root["name"].Scalar(), std::move(system), inputs, outputs);
        }

        std::shared_ptr<Formulation> readJointForm(const YamlReader &in, const YAML::Node &root)
        {
            Mechanism m;
            m.name = root["name"].Scalar();
            const std::string kind = in.string(in.require(root, "kind", "a joint-form mechanism"), "'kind'");
            if (kind != "planar" && kind != "spatial")
                in.fail(root["kind"], "unknown kind '" + kind + "' (expected planar or spatial)");
            m.planar = kind == "planar";
            const int dims = m.planar ? 2 : 3;

            const YAML::Node links = in.require(root, "links", "a joint-form mechanism");
            in.sequence(links, "'links' (the first is the ground)");
            if (links.size() < 2)
                in.fail(links, "expected at least two links (the ground and a moving link)");
            for (const auto &l : links)
            {
                const std::string name = in.identifier(l, "a link name");
                if (m.linkIndex(name) >= 0)
                    in.fail(l, "link '" + name + "' is listed twice");
                m.links.push_back(name);
            }

            const YAML::Node joints = in.require(root, "joints", "a joint-form mechanism");
            in.sequence(joints, "'joints'");
            std::set<std::string> jointNames;
            for (const auto &node : joints)
            {
                in.map(node, "a joint");
                in.checkKeys(node, {"name", "type", "between", "at", "axis", "actuated", "limits"}, "a joint");
                Joint j;
                j.name = in.identifier(in.require(node, "name", "a joint"), "a joint name");
                if (!jointNames.insert(j.name).second)
                    in.fail(node["name"], "joint '" + j.name + "' is defined twice");
                if (j.name.rfind("out.", 0) == 0)
                    in.fail(node["name"], "joint names may not start with 'out.' (reserved for outputs)");
                const std::string what = "joint '" + j.name + "'";
                const YAML::Node typeNode = in.require(node, "type", what);
                const std::string type = in.string(typeNode, "the joint type");
                const std::vector<std::string> allowedTypes =
                    m.planar ? std::vector<std::string>{"revolute", "prismatic"}
                             : std::vector<std::string>{"revolute", "prismatic", "spherical", "universal"};
                if (std::find(allowedTypes.begin(), allowedTypes.end(), type) == allowedTypes.end())
                    in.fail(typeNode, "unknown joint type '" + type + "' for a " + kind + " mechanism (expected " +
                                          joinNames(allowedTypes) + ")");
                j.type = type == "revolute"    ? JointType::Revolute
                         : type == "prismatic" ? JointType::Prismatic
                         : type == "spherical" ? JointType::Spherical
                                               : JointType::Universal;

                const YAML::Node between = in.require(node, "between", what);
                if (!between.IsSequence() || between.size() != 2)
                    in.fail(between, "expected 'between' of " + what + " as a list of two link names");
                const std::string a = in.string(between[0], "a link name"), b = in.string(between[1], "a link name");
                j.first = m.linkIndex(a);
                j.second = m.linkIndex(b);
                if (j.first < 0)
                    in.fail(between[0], what + " refers to link '" + a + "', which is not in 'links'");
                if (j.second < 0)
                    in.fail(between[1], what + " refers to link '" + b + "', which is not in 'links'");
                if (j.first == j.second)
                    in.fail(between, what + " connects link '" + a + "' to itself");

                const YAML::Node at = in.require(node, "at", what);
                in.map(at, "'at' of " + what + " ({" + a + ": [...], " + b + ": [...]})");
                in.checkKeys(at, {a, b}, "'at' of " + what);
                j.atFirst = in.vector(in.require(at, a, "'at' of " + what), dims, "the point of " + what + " in " + a);
                j.atSecond = in.vector(in.require(at, b, "'at' of " + what), dims, "the point of " + what + " in " + b);

                const YAML::Node axis = node["axis"];
                std::vector<std::string> axisLinks;
                if (j.type == JointType::Prismatic)
                    axisLinks = {a};
                else if (!m.planar && (j.type == JointType::Revolute || j.type == JointType::Universal))
                    axisLinks = {a, b};
                if (axisLinks.empty() && axis)
                    in.fail(axis, what + " takes no 'axis' (" +
                                      (m.planar ? std::string("planar revolute axes are normal to the plane")
                                                : std::string("a spherical joint has no axis")) + ")");
                if (!axisLinks.empty())
                {
                    if (!axis)
                        in.fail(node, what + " needs 'axis' in " + joinNames(axisLinks));
                    in.map(axis, "'axis' of " + what);
                    in.checkKeys(axis, axisLinks, "'axis' of " + what);
                    j.axisFirst = in.axis(in.require(axis, a, "'axis' of " + what), dims, "the axis of " + what + " in " + a);
                    if (axisLinks.size() == 2)
                        j.axisSecond = in.axis(in.require(axis, b, "'axis' of " + what), dims, "the axis of " + what + " in " + b);
                }
                const bool oneDof = j.type == JointType::Revolute || j.type == JointType::Prismatic;
                if (const YAML::Node act = node["actuated"])
                {
                    j.actuated = in.boolean(act, "'actuated'");
                    if (j.actuated && !oneDof)
                        in.fail(act, "only revolute and prismatic joints can be actuated");
                }
                if (const YAML::Node limits = node["limits"])
                {
                    if (!oneDof)
                        in.fail(limits, "limits are supported on revolute and prismatic joints only");
                    j.limits = in.range(limits, "the limits of " + what);
                    if (j.type == JointType::Revolute && j.limits->width() > 2.0 * M_PI)
                        in.fail(limits, "the limits of revolute " + what + " span more than 2*pi");
                }
                m.joints.push_back(j);
            }

            // Every link must be connected to the ground.
            std::vector<bool> reached(m.links.size(), false);
            std::queue<int> open;
            open.push(0);
            reached[0] = true;
            while (!open.empty())
            {
                const int l = open.front();
                open.pop();
                for (const Joint &j : m.joints)
                    for (const int other : {j.first == l ? j.second : -1, j.second == l ? j.first : -1})
                        if (other >= 0 && !reached[other])
                        {
                            reached[other] = true;
                            open.push(other);
                        }
            }
            for (std::size_t l = 0; l < m.links.size(); ++l)
                if (!reached[l])
                    in.fail(links[l], "link '" + m.links[l] + "' is not connected to the ground '" + m.links[0] + "' by any chain of joints");

            if (const YAML::Node out = root["output"])
            {
                in.map(out, "'output' ({point: {link: L, at: [...]}} or {pose: {link: L}})");
                in.checkKeys(out, {"point", "pose"}, "'output'");
                if (out.size() != 1)
                    in.fail(out, "expected 'output' to have exactly one of 'point' or 'pose'");
                const bool point = static_cast<bool>(out["point"]);
                const YAML::Node spec = in.map(point ? out["point"] : out["pose"], "the output");
                in.checkKeys(spec, point ? std::vector<std::string>{"link", "at"} : std::vector<std::string>{"link"}, "the output");
                const YAML::Node linkNode = in.require(spec, "link", "the output");
                const std::string link = in.string(linkNode, "a link name");
                m.output.link = m.linkIndex(link);
                if (m.output.link < 0)
                    in.fail(linkNode, "the output refers to link '" + link + "', which is not in 'links'");
                if (m.output.link == 0)
                    in.fail(linkNode, "the output link cannot be the ground");
                m.output.type = point ? Output::Type::Point : Output::Type::Pose;
                if (point)
                    m.output.at = in.vector(in.require(spec, "at", "a point output"), dims, "the output point");
            }
            try
            {
                return std::make_shared<JointFormulation>(std::move(m));
            }
            catch (const std::invalid_argument &e)
            {
                in.fail(joints, e.what());
            }
        }
    }

    MechanismFile loadMechanismFile(const std::string &path)
    {
        MechanismFile file;
        file.path = path;
        file.root = loadYamlFile(path);
        YamlReader in(path);
        const YAML::Node &root = file.root;
        if (!root.IsMap())
            in.fail(root, "expected a mechanism description (a map with 'name' and either 'variables'/'equations' or 'kind'/'links'/'joints')");
        for (const auto &kv : root)
            if (kv.first.Scalar() == "hexapod")
                in.fail(kv.first, "this is a hexapod file (it has a 'hexapod:' section, docs/yaml-format.md §10), not a "
                                  "mechanism file: hexapods are read by 'check', 'plan' and 'wrench-slice'");
        in.checkKeys(root, {"name", "description", "seed", "constants", "variables", "equations", "inputs", "outputs", "auxiliary",
                            "kind", "links", "joints", "output", "planning", "geometry", "world", "allow_collision",
                            "validity"},
                     "a mechanism file");
        file.name = in.string(in.require(root, "name", "a mechanism file"), "'name'");
        if (const YAML::Node d = root["description"])
            file.description = in.string(d, "'description'");
        in.readConstants(root["constants"]);
        file.constants = in.constants();

        const bool equationForm = root["variables"] || root["equations"];
        const bool jointForm = root["kind"] || root["links"] || root["joints"] || root["output"];
        if (equationForm && jointForm)
            in.fail(root, "a mechanism is either in equation form ('variables', 'equations') or in joint form ('kind', 'links', 'joints'), not both");
        if (!equationForm && !jointForm)
            in.fail(root, "expected either 'variables' and 'equations' (equation form) or 'kind', 'links' and 'joints' (joint form)");
        if (jointForm)
        {
            for (const char *key : {"inputs", "outputs"})
                if (root[key])
                    in.fail(root[key], std::string("'") + key + "' belongs to the equation form; in joint form mark joints 'actuated: true' and use 'output'");
            if (root["auxiliary"])
                in.fail(root["auxiliary"], "'auxiliary' belongs to the equation form (a joint-form formulation has no user variables)");
        }
        file.formulation = equationForm ? readEquationForm(in, root) : readJointForm(in, root);
        // Task sections and the CLI's name=value options name coordinates: a constant may not take
        // a coordinate's name (a joint's, in joint form; the equation form checks its variables).
        if (const YAML::Node constants = root["constants"])
            for (const auto &kv : constants)
                if (file.formulation->coordinateIndex(kv.first.Scalar()) >= 0)
                    in.fail(kv.first, "constant '" + kv.first.Scalar() +
                                          "' has the name of a named coordinate of this mechanism: rename it");

        const YAML::Node mobilityNode = equationForm ? (root["inputs"] ? root["inputs"] : root["variables"]) : root["joints"];
        file.mobilityLine = mobilityNode.Mark().line + 1;
        file.mobilityColumn = mobilityNode.Mark().column + 1;

        if (const YAML::Node seed = root["seed"])
        {
            in.map(seed, "'seed' (named coordinate: value)");
            for (const auto &kv : seed)
            {
                const std::string name = in.string(kv.first, "a coordinate name");
                if (file.formulation->coordinateIndex(name) < 0)
                    in.fail(kv.first, "'seed' names '" + name + "', which is not a named coordinate of this mechanism");
                if (file.seed.count(name))
                    in.fail(kv.first, "'" + name + "' is given twice in 'seed'");
                file.seed[name] = in.number(kv.second, "the seed of '" + name + "'");
            }
        }
        return file;
    }

    MobilityReport checkMobility(const MechanismFile &file)
    {
        MobilityReport report = analyseMobility(*file.formulation, file.seed);
        if (!report.problem.empty())
            throw InputError(file.path, file.mobilityLine, file.mobilityColumn, report.problem);
        return report;
    }

    void requireIndependentEquations(const MechanismFile &file, const MobilityReport &report, const std::string &who)
    {
        const int rank = report.variables - report.mobility;
        if (!report.assembled || rank >= report.equations)
            return;
        std::ostringstream message;
        const bool jointForm = dynamic_cast<const JointFormulation *>(file.formulation.get()) != nullptr;
        message << "its " << report.equations << " equations have rank " << rank << " at "
                << (file.seed.empty() ? "the assembly found" : "the seed's assembly") << ": " << who
                << " need independent equations ("
                << (jointForm ? "write the mechanism without its redundant constraints, e.g. in equation form"
                              : "remove the equations that follow from the others")
                << ")";
        throw InputError(file.path, file.mobilityLine, file.mobilityColumn, message.str());
    }

    std::map<std::string, double> parseAssignments(const std::string &text, const std::map<std::string, double> &constants)
    {
        const solver::SymbolResolver resolve = [&constants](const std::string &name) -> std::optional<solver::Expression> {
            if (const auto c = constants.find(name); c != constants.end())
                return solver::Expression(c->second);
            return std::nullopt;
        };
        std::map<std::string, double> values;
        if (boost::algorithm::trim_copy(text).empty())
            return values;
        std::vector<std::string> items;  // an empty item, also after a last ',', is an error
        boost::algorithm::split(items, text, boost::algorithm::is_any_of(","));
        for (const std::string &item : items)
        {
            const auto eq = item.find('=');
            if (item.find_first_not_of(" \t") == std::string::npos)
                throw std::invalid_argument("expected name=value, got an empty item in '" + text + "'");
            if (eq == std::string::npos || eq == 0)
                throw std::invalid_argument("expected name=value, got '" + item + "'");
            const std::string name = boost::algorithm::trim_copy(item.substr(0, eq));  // spaces around it are not part of it
            if (name.empty())
                throw std::invalid_argument("expected name=value, got '" + item + "'");
            if (values.count(name))
                throw std::invalid_argument("'" + name + "' is given twice");
            const std::string expected = "expected a finite number for '" + name + "', got '" + item.substr(eq + 1) + "'";
            try
            {
                const solver::Expression e =
                    solver::parseExpression(item.substr(eq + 1), resolve);
                if (!e.isConstant() || !std::isfinite(e.constantValue()))
                    throw std::invalid_argument("");
                values[name] = e.constantValue();
            }
            catch (const solver::ExpressionError &e)
            {
                throw std::invalid_argument(expected + ": " + e.what());  // e.g. an unknown symbol
            }
            catch (const std::exception &)
            {
                throw std::invalid_argument(expected);
            }
        }
        return values;
    }
}
