#include "singularis/plugins/ValidityCheckers.h"

#include <filesystem>

#include <ompl/util/Console.h>

#include "singularis/mechanisms/Geometry.h"
#include "singularis/mechanisms/SingularitySystem.h"
#include "singularis/mechanisms/YamlReader.h"
#include "singularis/state_spaces/BoxSetFile.h"
#include "singularis/state_spaces/BoxSetValidityChecker.h"
#include "singularis/state_spaces/FclValidityChecker.h"

namespace singularis::plugins
{
    namespace
    {
        std::shared_ptr<state_spaces::ConfigurationValidityChecker> makeFcl(const ValidityCheckerRequest &r)
        {
            mechanisms::YamlReader in(r.file->path);
            if (!r.options.IsNull() && !(r.options.IsMap() && r.options.size() == 0))
                in.fail(r.options, "'fcl' takes no options");
            const auto joint = std::dynamic_pointer_cast<const mechanisms::JointFormulation>(r.file->formulation);
            const mechanisms::MechanismGeometry geometry = mechanisms::loadGeometry(*r.file);
            if (!joint || geometry.empty())
                in.fail(r.entry, "'fcl' needs link 'geometry' or 'world: obstacles' in a joint-form mechanism");
            return std::make_shared<state_spaces::FclValidityChecker>(
                r.si, std::make_shared<state_spaces::CollisionModel>(joint, geometry),
                state_spaces::configurationMap(r.constraint));
        }

        /** The box set of a `singularity_boxes` / `workspace_boxes` entry: {file: boxes.json} or
            {sigma: S, [set: SET], [time_limit: T], [max_boxes: K]} on the problem's slice. */
        solver::BoxSet boxSet(const ValidityCheckerRequest &r, const std::string &name, const std::string &defaultSet,
                              double &margin)
        {
            mechanisms::YamlReader in(r.file->path);
            in.readConstants(r.file->root["constants"]);
            const YAML::Node o = r.options;
            if (!o || !o.IsMap())
                in.fail(r.entry, "'" + name + "' needs options: {file: boxes.json, margin: m} or {sigma: s, set: ..., margin: m}");
            in.checkKeys(o, {"file", "margin", "sigma", "set", "time_limit", "max_boxes"}, "'" + name + "'");
            margin = 0.0;
            if (o["margin"])
            {
                margin = in.number(o["margin"], "'margin'");
                if (!(margin >= 0.0))
                    in.fail(o["margin"], "expected 'margin' as a non-negative number");
            }
            const mechanisms::Formulation &f = *r.file->formulation;
            const int nq = r.constraint->configurationDimension();
            if (o["file"].IsDefined() == o["sigma"].IsDefined())
                in.fail(o, "'" + name + "' needs exactly one of 'file' (a saved boxes.json) and 'sigma' (compute the set)");
            if (const YAML::Node fileNode = o["file"])
            {
                for (const char *key : {"set", "time_limit", "max_boxes"})
                    if (o[key])
                        in.fail(o[key], std::string("'") + key + "' belongs to a computed set ('sigma'), not to a saved one");
                std::filesystem::path path = in.string(fileNode, "'file'");
                if (path.is_relative())
                    path = std::filesystem::path(r.file->path).parent_path() / path;
                state_spaces::BoxSetFile saved;
                try
                {
                    saved = state_spaces::readBoxSetFile(path.string());
                }
                catch (const std::runtime_error &e)
                {
                    in.fail(fileNode, e.what());
                }
                const std::vector<std::string> names = f.system().variableNames();
                if (saved.configurationVariables != nq ||
                    !std::equal(names.begin(), names.end(), saved.boxes.variables.begin()))
                    in.fail(fileNode, "the boxes of '" + path.string() + "' are not over this mechanism's variables (" +
                                          mechanisms::joinNames(names) + ")");
                return saved.boxes;
            }
            solver::BranchAndPruneOptions options;
            options.sigma = in.number(o["sigma"], "'sigma'");
            if (!(options.sigma > 0.0))
                in.fail(o["sigma"], "expected 'sigma' as a positive number");
            if (o["time_limit"])
            {
                options.timeLimit = in.number(o["time_limit"], "'time_limit' (seconds)");
                if (!(options.timeLimit > 0.0))
                    in.fail(o["time_limit"], "expected 'time_limit' as a positive number of seconds");
            }
            if (o["max_boxes"])
                options.maxBoxes = in.integer(o["max_boxes"], "'max_boxes'");
            mechanisms::SingularitySet set = mechanisms::SingularitySet::CSpace;
            const YAML::Node setNode = o["set"];
            try
            {
                set = mechanisms::parseSingularitySet(setNode ? in.string(setNode, "'set'") : defaultSet);
                mechanisms::SingularitySystemOptions systemOptions;
                systemOptions.extraEquations = r.fixedEquations;
                const mechanisms::SingularitySystem system = mechanisms::buildSingularitySystem(f, set, systemOptions);
                return r.registry->solvers().get("branch_and_prune")(system.system, options);
            }
            catch (const std::invalid_argument &e)
            {
                in.fail(setNode ? setNode : o, e.what());
            }
        }

        ValidityCheckerFactory boxChecker(const std::string &name, const std::string &defaultSet,
                                          state_spaces::BoxSetValidityChecker::Mode mode)
        {
            return [=](const ValidityCheckerRequest &r) -> std::shared_ptr<state_spaces::ConfigurationValidityChecker> {
                double margin = 0.0;
                const solver::BoxSet boxes = boxSet(r, name, defaultSet, margin);
                if (!boxes.stats.complete)
                    OMPL_WARN("%s: the box set is incomplete (a limit stopped its computation); the part of the set it "
                              "misses is not %s", name.c_str(), mode == state_spaces::BoxSetValidityChecker::Mode::Avoid
                                                                    ? "avoided" : "allowed");
                return std::make_shared<state_spaces::BoxSetValidityChecker>(
                    r.si, boxes, r.constraint->configurationDimension(), margin, mode,
                    state_spaces::configurationMap(r.constraint));
            };
        }
    }

    void addBuiltinValidityCheckers(PluginRegistry &registry)
    {
        registry.validityCheckers().add("fcl", &makeFcl, "collisions of the links and obstacles (FCL 0.7, broadphase)");
        registry.validityCheckers().add(
            "singularity_boxes", boxChecker("singularity_boxes", "forward", state_spaces::BoxSetValidityChecker::Mode::Avoid),
            "invalid inside the boxes of a singularity set, inflated by a margin (R-tree)");
        registry.validityCheckers().add(
            "workspace_boxes", boxChecker("workspace_boxes", "cspace", state_spaces::BoxSetValidityChecker::Mode::Require),
            "invalid outside the boxes of a workspace or C-space set, inflated by a margin (R-tree)");
    }

    std::shared_ptr<state_spaces::AllValidityChecker>
    makeValidityChecker(const PluginRegistry &registry, const mechanisms::MechanismFile &file,
                        const std::shared_ptr<const state_spaces::MechanismConstraint> &constraint,
                        const std::vector<solver::Expression> &fixedEquations, const ompl::base::SpaceInformationPtr &si,
                        std::shared_ptr<const state_spaces::ConfigurationValidityChecker> domain)
    {
        std::vector<state_spaces::AllValidityChecker::Part> parts = {{"domain", std::move(domain)}};
        if (const YAML::Node list = file.root["validity"])
        {
            mechanisms::YamlReader in(file.path);
            in.sequence(list, "'validity' (a list of checker names or {name: options})");
            for (const YAML::Node &entry : list)
            {
                ValidityCheckerRequest request{&file, constraint, fixedEquations, si, entry, YAML::Node(), &registry};
                std::string name;
                if (entry.IsMap() && entry.size() == 1)
                {
                    name = in.string(entry.begin()->first, "a validity checker name");
                    request.options = entry.begin()->second;
                }
                else if (entry.IsScalar())
                    name = in.string(entry, "a validity checker name");
                else
                    in.fail(entry, "expected a validity checker name or {name: options}");
                if (!registry.validityCheckers().has(name))
                    in.fail(entry, "unknown validity checker '" + name + "' (known: " +
                                       mechanisms::joinNames(registry.validityCheckers().names()) + ")");
                for (const auto &p : parts)
                    if (p.first == name)
                        in.fail(entry, "validity checker '" + name + "' is listed twice");
                parts.emplace_back(name, registry.validityCheckers().get(name)(request));
            }
        }
        return std::make_shared<state_spaces::AllValidityChecker>(si, std::move(parts));
    }

    void installValidityCheckers(planners::PlanningContext &context, const planners::PlanningProblem &problem,
                                 const PluginRegistry &registry)
    {
        if (!problem.file.root["validity"])
            return;
        auto domain = std::dynamic_pointer_cast<const state_spaces::ConfigurationValidityChecker>(
            context.setup->getStateValidityChecker());
        context.setup->setStateValidityChecker(makeValidityChecker(registry, problem.file, context.constraint,
                                                                   planners::fixedEquations(problem),
                                                                   context.setup->getSpaceInformation(), domain));
    }
}
