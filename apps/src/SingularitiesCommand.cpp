// `singularis singularities`: box approximation of a singularity set (book Sect. 2.1-2.3, 3.3),
// its points, and portraits (Sect. 3.4).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include <unistd.h>

#include <boost/algorithm/string.hpp>
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include "CommandLine.h"
#include "Commands.h"
#include "InterruptWatcher.h"
#include "SingularitiesCommand.h"
#include "OutputFile.h"
#include "Portrait.h"
#include "PortraitHtml.h"
#include "PortraitProjection.h"
#include "PortraitSvg.h"
#include "singularis/mechanisms/MechanismFile.h"
#include "singularis/mechanisms/SingularPoints.h"
#include "singularis/mechanisms/SingularitySystem.h"
#include "singularis/solver/BranchAndPrune.h"

namespace po = boost::program_options;

namespace singularis::apps
{
    namespace
    {
        const char *kUsage =
            "usage: singularis singularities FILE.yaml --set SET --sigma S --out BOXES.json\n"
            "         [--points POINTS.json] [--max-points M] [--threads N] [--time-limit T] [--max-boxes K]\n"
            "         [--epsilon E] [--rho R] [--fix name=value,...] [--plot NAME,NAME[,NAME] --svg FILE [--html FILE]]\n"
            "         [--quiet]\n"
            "  SET: forward, inverse, RI, RO, II, IO, RPM, IIM or cspace";

        nlohmann::json optionalNumber(const std::optional<double> &v)
        {
            return v ? jsonNumber(*v) : nlohmann::json(nullptr);
        }

        nlohmann::json pointsJson(const mechanisms::Formulation &f, const mechanisms::SingularitySystem &s,
                                  const mechanisms::SingularPoints &points, const solver::SolverStats &stats,
                                  bool interrupted)
        {
            nlohmann::json j;
            j["set"] = toString(s.set);
            // As in the boxes' stats: the points of a run a limit stopped may miss parts of the set.
            j["complete"] = stats.complete;
            j["interrupted"] = interrupted;
            j["clusters"] = points.clusters.size();
            j["points"] = nlohmann::json::array();
            for (const auto &p : points.points)
            {
                nlohmann::json point;
                point["coordinates"] = nlohmann::json::object();
                for (const auto &[name, value] : f.coordinateValues(p.q, false))
                    point["coordinates"][name] = jsonNumber(value);
                point["output"] = nlohmann::json::object();
                for (const auto &[name, value] : f.coordinateValues(p.q, true))
                    point["output"][name] = jsonNumber(value);
                point["variables"] = nlohmann::json::object();
                for (int i = 0; i < s.configurationVariables; ++i)
                    point["variables"][s.system.variable(i).name] = jsonNumber(p.q[i]);
                point["lambda"] = nlohmann::json::array();
                for (const int v : s.lambda)
                    point["lambda"].push_back(jsonNumber(p.x[v]));
                point["residual"] = jsonNumber(p.residual);
                point["system_residual"] = jsonNumber(p.systemResidual);
                point["converged"] = p.converged;
                point["cluster"] = p.cluster;
                point["cluster_boxes"] = points.clusters[p.cluster].boxes.size();
                point["box"] = p.box;
                point["representative"] = p.representative;
                point["sigma_min_Ly"] = optionalNumber(p.sigmaMinLy);
                point["sigma_min_Lz"] = optionalNumber(p.sigmaMinLz);
                point["det_Ly"] = optionalNumber(p.detLy);
                point["det_Lz"] = optionalNumber(p.detLz);
                point["types"] = nlohmann::json::array();
                for (const auto t : p.types)
                    point["types"].push_back(toString(t));
                j["points"].push_back(std::move(point));
            }
            return j;
        }

        std::string formatSeconds(double s)
        {
            std::ostringstream o;
            o << std::fixed << std::setprecision(1) << s << " s";
            return o.str();
        }

        /** {"lo": [...], "hi": [...]} of a box. */
        nlohmann::json boxJson(const solver::Box &box)
        {
            nlohmann::json lo = nlohmann::json::array(), hi = nlohmann::json::array();
            for (const auto &r : box)
            {
                lo.push_back(jsonNumber(r.lo));
                hi.push_back(jsonNumber(r.hi));
            }
            return {{"lo", std::move(lo)}, {"hi", std::move(hi)}};
        }

        /** The variables whose sides σ does not bound (Variable::auxiliary). */
        nlohmann::json auxiliaryNames(const solver::System &system)
        {
            nlohmann::json names = nlohmann::json::array();
            for (const auto &v : system.variables())
                if (v.auxiliary)
                    names.push_back(v.name);
            return names;
        }
    }

    nlohmann::json boxesJson(const mechanisms::SingularitySystem &s, const solver::BoxSet &set,
                             const solver::BranchAndPruneOptions &options, bool interrupted)
    {
        nlohmann::json j;
        j["set"] = toString(s.set);
        j["variables"] = set.variables;
        j["boxes"] = nlohmann::json::array();
        for (const auto &b : set.boxes)
        {
            nlohmann::json box = boxJson(b.box);
            box["certified"] = b.certified;
            j["boxes"].push_back(std::move(box));
        }
        // What a limit left unexplored: with `boxes`, an enclosure of the whole set.
        j["pending"] = nlohmann::json::array();
        for (const auto &b : set.pending)
            j["pending"].push_back(boxJson(b));
        const solver::SolverStats &st = set.stats;
        j["stats"] = {{"time_s", st.timeSeconds},       {"boxes_processed", st.boxesProcessed},
                      {"lps_solved", st.lpsSolved},     {"solution_boxes", st.solutionBoxes},
                      {"empty_boxes", st.emptyBoxes},   {"complete", st.complete},
                      {"interrupted", interrupted},     {"pending_boxes", st.pendingBoxes},
                      {"certified_boxes", st.certifiedBoxes}, {"lps_failed", st.lpsFailed},
                      {"eliminated_variables", st.eliminatedVariables}};
        j["parameters"] = {{"sigma", options.sigma},   {"rho", options.rho},
                           {"threads", options.threads}, {"time_limit_s", jsonNumber(options.timeLimit)},
                           {"max_boxes", options.maxBoxes}};
        j["system"] = {{"description", s.description},
                       {"equations", s.system.numEquations()},
                       {"inequalities", s.system.inequalities().size()},
                       {"variables", s.system.numVariables()},
                       {"auxiliary_variables", auxiliaryNames(s.system)},
                       {"configuration_variables", s.configurationVariables},
                       {"kernel_equation", s.kernelEquation}};
        return j;
    }

    int singularitiesCommand(const std::vector<std::string> &args)
    {
        po::options_description options("singularis singularities");
        // clang-format off
        options.add_options()
            ("file", po::value<std::string>()->required(), "mechanism file")
            ("set", po::value<std::string>()->required(), "forward, inverse, RI, RO, II, IO, RPM, IIM or cspace")
            ("sigma", po::value<double>()->required(), "box size threshold sigma of Algorithm 3.1")
            ("rho", po::value<double>()->default_value(0.9), "reduction ratio rho of Algorithm 3.1")
            ("threads", po::value<int>()->default_value(1), "solver threads")
            ("time-limit", po::value<double>(), "seconds; stop and keep what was found")
            ("max-boxes", po::value<long>()->default_value(0), "bound on boxes processed (0: none)")
            ("epsilon", po::value<double>()->default_value(1e-4), "epsilon of the nonzero conditions (3.21)/(3.22)")
            ("fix", po::value<std::string>()->default_value(""), "named coordinates fixed to cut a slice, name=value,...")
            ("out", po::value<std::string>()->required(), "boxes.json")
            ("points", po::value<std::string>(), "points.json: one Newton-refined, classified configuration per cluster")
            ("max-points", po::value<long>()->default_value(200), "cap on the points")
            ("plot", po::value<std::string>(), "NAME,NAME[,NAME]: named coordinates or variables to project on")
            ("svg", po::value<std::string>(), "portrait SVG (with --plot)")
            ("html", po::value<std::string>(), "3-D viewer (with 3 --plot names; default: the SVG path with .html)")
            ("quiet", "no progress on stderr");
        // clang-format on
        const po::variables_map vm = parseCommandLine(args, options, "file", kUsage);
        mechanisms::SingularitySet set{};
        std::map<std::string, double> fixed;
        std::vector<std::string> plotNames;
        try
        {
            set = mechanisms::parseSingularitySet(vm["set"].as<std::string>());
        }
        catch (const std::invalid_argument &e)
        {
            throw UsageError{std::string(e.what()) + "\n" + kUsage};
        }
        auto fail = [](const std::string &message) { return UsageError{message + "\n" + kUsage}; };
        const double sigma = vm["sigma"].as<double>(), rho = vm["rho"].as<double>();
        const double epsilon = vm["epsilon"].as<double>();
        if (!(sigma > 0) || !std::isfinite(sigma))
            throw fail("--sigma must be a positive number");
        if (!(rho > 0 && rho < 1))
            throw fail("--rho must be in (0, 1)");
        if (!(epsilon > 0) || !std::isfinite(epsilon))
            throw fail("--epsilon must be a positive number");
        if (epsilon >= 1.0)  // λ has unit norm: m_v^T m_v >= ε >= 1 would leave RI, RO, II, IO empty
            throw fail("--epsilon must be below 1 (the multipliers have unit norm, (3.21)-(3.22))");
        if (vm["threads"].as<int>() < 1)
            throw fail("--threads must be at least 1");
        if (vm["max-points"].as<long>() < 0)
            throw fail("--max-points must be 0 or positive");
        if (!vm["max-points"].defaulted() && !vm.count("points"))
            throw fail("--max-points needs --points FILE");
        if (vm.count("time-limit") && !(vm["time-limit"].as<double>() > 0))
            throw fail("--time-limit must be positive");
        if (vm["max-boxes"].as<long>() < 0)
            throw fail("--max-boxes must be 0 (none) or positive");
        if (vm.count("plot") != vm.count("svg"))
            throw fail(vm.count("plot") ? "--plot needs --svg FILE" : "--svg needs --plot NAME,NAME[,NAME]");
        if (vm.count("html") && !vm.count("plot"))
            throw fail("--html needs --plot NAME,NAME,NAME");
        if (vm.count("plot"))
        {
            boost::split(plotNames, vm["plot"].as<std::string>(), boost::is_any_of(","));
            for (auto &name : plotNames)
                boost::trim(name);
            if (plotNames.size() < 2 || plotNames.size() > 3 ||
                std::any_of(plotNames.begin(), plotNames.end(), [](const std::string &n) { return n.empty(); }))
                throw fail("--plot needs 2 or 3 comma-separated names, got '" + vm["plot"].as<std::string>() + "'");
            for (std::size_t k = 1; k < plotNames.size(); ++k)
                if (std::find(plotNames.begin(), plotNames.begin() + static_cast<std::ptrdiff_t>(k), plotNames[k]) !=
                    plotNames.begin() + static_cast<std::ptrdiff_t>(k))
                    throw fail("--plot names '" + plotNames[k] + "' twice: it needs different names");
            if (vm.count("html") && plotNames.size() != 3)
                throw fail("--html needs 3 --plot names");
        }
        // Every output is checked before the computation, and they must be distinct files.
        std::vector<std::string> targets{vm["out"].as<std::string>()};
        if (vm.count("points"))
            targets.push_back(vm["points"].as<std::string>());
        if (vm.count("svg"))
        {
            targets.push_back(vm["svg"].as<std::string>());
            if (plotNames.size() == 3)
                targets.push_back(vm.count("html") ? vm["html"].as<std::string>()
                                                   : std::filesystem::path(vm["svg"].as<std::string>()).replace_extension(".html").string());
        }
        checkOutputs(targets, {vm["file"].as<std::string>()});

        const mechanisms::MechanismFile file = mechanisms::loadMechanismFile(vm["file"].as<std::string>());
        try  // after the file: the values may use its constants
        {
            fixed = mechanisms::parseAssignments(vm["fix"].as<std::string>(), file.constants);
        }
        catch (const std::invalid_argument &e)
        {
            throw UsageError{std::string(e.what()) + "\n" + kUsage};
        }
        mechanisms::requireIndependentEquations(file, mechanisms::checkMobility(file),
                                                "the singularity systems");
        const mechanisms::Formulation &f = *file.formulation;

        mechanisms::SingularitySystem system;
        std::optional<PortraitProjection> projection;
        try
        {
            mechanisms::SingularitySystemOptions systemOptions;
            systemOptions.epsilon = epsilon;
            systemOptions.extraEquations = f.fixingEquations(fixed);
            systemOptions.extraInequalities = f.fixingBranches(fixed);
            system = mechanisms::buildSingularitySystem(f, set, systemOptions);
            if (!plotNames.empty())
                projection.emplace(f, system.system, plotNames);
        }
        catch (const std::invalid_argument &e)
        {
            throw fail(file.path + ": " + e.what());
        }

        solver::BranchAndPruneOptions solverOptions;
        solverOptions.sigma = sigma;
        solverOptions.rho = rho;
        solverOptions.threads = static_cast<unsigned>(vm["threads"].as<int>());
        if (vm.count("time-limit"))
            solverOptions.timeLimit = vm["time-limit"].as<double>();
        solverOptions.maxBoxes = vm["max-boxes"].as<long>();
        const bool quiet = vm.count("quiet") > 0;
        const bool terminal = isatty(STDERR_FILENO);
        if (!quiet)
        {
            std::cerr << toString(set) << " singularities of " << file.name << ": " << system.description << "\n";
            solverOptions.progress = [terminal](const solver::SolverStats &s, long pending) {
                std::cerr << (terminal ? "\r" : "") << "boxes processed " << s.boxesProcessed << ", pending " << pending
                          << ", solution boxes " << s.solutionBoxes << ", elapsed " << formatSeconds(s.timeSeconds)
                          << (terminal ? "   " : "\n") << std::flush;
            };
        }

        solver::BoxSet boxes;
        bool interrupted = false;
        {
            InterruptWatcher watcher;
            solverOptions.interrupt = &watcher.flag();
            boxes = solver::branchAndPrune(system.system, solverOptions);
            interrupted = watcher.flag();
        }
        if (!quiet && terminal)
            std::cerr << "\n";

        // Everything is computed before anything is written.
        std::vector<std::pair<std::string, std::string>> outputs;
        outputs.emplace_back(vm["out"].as<std::string>(), boxesJson(system, boxes, solverOptions, interrupted).dump(1) + "\n");
        std::size_t clusters = 0;
        if (vm.count("points"))
        {
            mechanisms::SingularPointsOptions pointOptions;
            pointOptions.maxPoints = static_cast<std::size_t>(vm["max-points"].as<long>());
            const mechanisms::SingularPoints points = mechanisms::singularPoints(f, system, boxes, pointOptions);
            clusters = points.clusters.size();
            outputs.emplace_back(vm["points"].as<std::string>(), pointsJson(f, system, points, boxes.stats, interrupted).dump(1) + "\n");
        }
        if (projection)
        {
            Portrait portrait;
            std::ostringstream title;
            title << file.name << ": " << toString(set) << " singularities, sigma = " << sigma << ", " << boxes.boxes.size()
                  << " boxes" << (boxes.stats.complete ? "" : " (incomplete)");
            portrait.title = title.str();
            portrait.axes = projection->axes();
            PortraitLayer layer{toString(set), singularityColour(set), {}};
            for (const auto &b : boxes.boxes)
                projection->project(b.box, layer.boxes);
            portrait.layers.push_back(std::move(layer));
            const std::string svgPath = vm["svg"].as<std::string>();
            outputs.emplace_back(svgPath, portraitSvg(portrait));
            if (plotNames.size() == 3)
            {
                const std::string htmlPath = vm.count("html") ? vm["html"].as<std::string>()
                                                              : std::filesystem::path(svgPath).replace_extension(".html").string();
                outputs.emplace_back(htmlPath, portraitHtml(portrait));
            }
        }
        writeAllAtomically(outputs);

        const solver::SolverStats &st = boxes.stats;
        if (!quiet)
        {
            std::cerr << boxes.boxes.size() << " solution boxes in " << formatSeconds(st.timeSeconds) << " ("
                      << st.boxesProcessed << " boxes processed, " << st.lpsSolved << " LPs)";
            if (vm.count("points"))
                std::cerr << ", " << clusters << " cluster(s)";
            std::cerr << (st.complete ? "" : interrupted ? "; interrupted: incomplete" : "; stopped by a limit: incomplete")
                      << "\n";
            for (const auto &output : outputs)
                std::cerr << "wrote " << output.first << "\n";
        }
        return interrupted ? 130 : 0;
    }
}
