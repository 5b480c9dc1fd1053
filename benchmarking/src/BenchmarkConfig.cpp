#include "singularis/benchmarking/BenchmarkConfig.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "singularis/benchmarking/IniFile.h"
#include "singularis/mechanisms/InputError.h"
#include "singularis/mechanisms/YamlReader.h"

namespace singularis::benchmarking
{
    namespace
    {
        std::string lower(std::string text)
        {
            std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
            return text;
        }

        [[noreturn]] void fail(const ConfigEntry &e, const std::string &file, const std::string &message)
        {
            throw mechanisms::InputError(file, e.line, e.column, message);
        }

        double number(const ConfigEntry &e, const std::string &file, bool positive)
        {
            std::size_t used = 0;
            double v = std::nan("");
            try
            {
                v = std::stod(e.value, &used);
            }
            catch (const std::exception &)
            {
                used = 0;
            }
            if (used != e.value.size() || !std::isfinite(v) || (positive && !(v > 0.0)))
                fail(e, file, "expected '" + e.key + "' as a " + (positive ? "positive " : "") + "number, not '" + e.value + "'");
            return v;
        }

        unsigned integer(const ConfigEntry &e, const std::string &file, unsigned lowest)
        {
            const double v = number(e, file, false);
            if (v != std::floor(v) || v < lowest || v > 1e9)
                fail(e, file, "expected '" + e.key + "' as an integer of at least " + std::to_string(lowest) + ", not '" + e.value + "'");
            return static_cast<unsigned>(v);
        }

        bool boolean(const ConfigEntry &e, const std::string &file)
        {
            const std::string v = lower(e.value);
            if (v == "true" || v == "1" || v == "yes" || v == "on")
                return true;
            if (v == "false" || v == "0" || v == "no" || v == "off")
                return false;
            fail(e, file, "expected '" + e.key + "' as true or false, not '" + e.value + "'");
        }

        /** The registry name matching `name` case-insensitively. */
        std::string plannerName(const ConfigEntry &e, const std::string &file, const std::string &name,
                                const plugins::PluginRegistry &registry)
        {
            if (const std::string n = registry.planners().match(name); !n.empty())
                return n;
            fail(e, file, "unknown planner '" + name + "' (known: " + mechanisms::joinNames(registry.planners().names()) + ")");
        }

        /** The YAML twin as the entries of the INI form: `start: {q2: 1}` is `start.q2 = 1`, a
            list is comma-separated, `planner:` is a list of names or `{name: {parameter: value}}`. */
        std::vector<ConfigEntry> yamlEntries(const std::string &path)
        {
            const YAML::Node root = mechanisms::loadYamlFile(path);
            const mechanisms::YamlReader in(path);
            in.map(root, "a benchmark config (a map with 'problem', 'benchmark' and 'planner')");
            in.checkKeys(root, {"problem", "benchmark", "planner"}, "a benchmark config");
            std::vector<ConfigEntry> entries;
            auto add = [&](const std::string &section, const std::string &key, const YAML::Node &value) {
                std::string text;
                if (value.IsSequence())
                    for (const auto &item : value)
                        text += (text.empty() ? "" : ",") + in.string(item, "a list of names for '" + key + "'");
                else if (!value.IsNull())
                    text = in.string(value, "a scalar for '" + key + "'");
                entries.push_back({section, key, text, value.Mark().line + 1, value.Mark().column + 1});
            };
            for (const char *section : {"problem", "benchmark"})
                if (const YAML::Node node = root[section])
                    for (const auto &kv : in.map(node, std::string("'") + section + "'"))
                    {
                        const std::string key = in.string(kv.first, "a key");
                        if (kv.second.IsMap() && (key == "start" || key == "goal"))
                            for (const auto &c : kv.second)
                                add(section, key + "." + in.string(c.first, "a coordinate name"), c.second);
                        else
                            add(section, key, kv.second);
                    }
            if (const YAML::Node list = root["planner"])
                for (const auto &item : in.sequence(list, "'planner' (a list of planners)"))
                {
                    if (item.IsScalar())
                    {
                        add("planner", item.Scalar(), YAML::Node(YAML::NodeType::Null));
                        entries.back().line = item.Mark().line + 1;
                        entries.back().column = item.Mark().column + 1;
                        continue;
                    }
                    if (!item.IsMap() || item.size() != 1)
                        in.fail(item, "expected a planner name or {name: {parameter: value, ...}}");
                    const std::string name = in.string(item.begin()->first, "a planner name");
                    entries.push_back({"planner", name, "", item.Mark().line + 1, item.Mark().column + 1});
                    const YAML::Node parameters = item.begin()->second;
                    if (!parameters.IsNull())
                        for (const auto &kv : in.map(parameters, "the parameters of '" + name + "'"))
                            add("planner", name + "." + in.string(kv.first, "a parameter name"), kv.second);
                }
            return entries;
        }
    }

    BenchmarkConfig loadBenchmarkConfig(const std::string &path, const plugins::PluginRegistry &registry)
    {
        if (std::filesystem::is_directory(path))
            throw mechanisms::InputError(path, 0, 0, "is a folder, not a benchmark config (.cfg or .yaml)");
        const std::string extension = std::filesystem::path(path).extension().string();
        const std::vector<ConfigEntry> entries =
            extension == ".yaml" || extension == ".yml" ? yamlEntries(path) : readIniFile(path);
        BenchmarkConfig c;
        c.file = path;
        const ConfigEntry *world = nullptr;
        std::set<std::string> seen;  // section.key of the single-valued keys
        for (const ConfigEntry &e : entries)
        {
            if (e.section != "planner" && !seen.insert(e.section + "." + e.key).second)
                fail(e, path, "'" + e.key + "' is given twice in [" + e.section + "]");
            if (e.section == "problem")
            {
                const bool start = e.key.rfind("start.", 0) == 0, goal = e.key.rfind("goal.", 0) == 0;
                if (e.key == "name")
                    c.name = e.value;
                else if (e.key == "world")
                    world = &e;
                else if (start || goal)
                    (start ? c.overrides.start : c.overrides.goal)
                        .push_back({e.key.substr(start ? 6 : 5), number(e, path, false), path, e.line, e.column});
                else if (e.key == "statespace")
                {
                    std::stringstream items(e.value);
                    for (std::string item; std::getline(items, item, ',');)
                    {
                        item.erase(0, item.find_first_not_of(" \t"));
                        item.erase(item.find_last_not_of(" \t") + 1);
                        if (!registry.spaces().has(item))
                            fail(e, path, "unknown state space '" + item + "' (known: " +
                                              mechanisms::joinNames(registry.spaces().names()) + ")");
                        if (std::find(c.spaces.begin(), c.spaces.end(), item) != c.spaces.end())
                            fail(e, path, "state space '" + item + "' is given twice");
                        c.spaces.push_back(item);
                    }
                }
                else
                    fail(e, path, "unknown key '" + e.key + "' in [problem] (expected name, world, start.NAME, goal.NAME or statespace)");
            }
            else if (e.section == "benchmark")
            {
                if (e.key == "time_limit")
                    c.timeLimit = number(e, path, true);
                else if (e.key == "mem_limit")
                    c.memLimit = number(e, path, true);
                else if (e.key == "run_count")
                    c.runCount = integer(e, path, 1);
                else if (e.key == "output")
                {
                    if (e.value.empty())
                        fail(e, path, "expected 'output' as a log file name");
                    c.output = e.value;
                }
                else if (e.key == "simplify")
                    c.simplify = boolean(e, path);
                else if (e.key == "seed")
                    c.seed = integer(e, path, 1);
                else if (e.key == "save_paths")
                {
                    if (e.value == "none")
                        c.savePaths = SavePaths::None;
                    else if (e.value == "all")
                        c.savePaths = SavePaths::All;
                    else if (e.value == "shortest")
                        c.savePaths = SavePaths::Shortest;
                    else
                        fail(e, path, "expected 'save_paths' as none, all or shortest, not '" + e.value + "'");
                }
                else
                    fail(e, path, "unknown key '" + e.key + "' in [benchmark] (expected time_limit, mem_limit, run_count, "
                                  "output, save_paths, simplify or seed)");
            }
            else if (e.section == "planner")
            {
                const auto dot = e.key.find('.');
                const std::string planner = plannerName(e, path, e.key.substr(0, dot), registry);
                if (dot == std::string::npos)
                {
                    if (!e.value.empty())
                        fail(e, path, "expected a bare '" + e.key + "=' line (an instance) or '" + e.key + ".PARAMETER=VALUE'");
                    c.planners.push_back({planner, "", {}, e.line});
                    continue;
                }
                const std::string parameter = e.key.substr(dot + 1);
                if (parameter.empty())
                    fail(e, path, "expected a parameter name after '" + e.key + "'");
                // A parameter belongs to the last instance of its planner (declared implicitly if none).
                auto instance = std::find_if(c.planners.rbegin(), c.planners.rend(),
                                             [&](const PlannerInstance &p) { return p.planner == planner; });
                if (instance == c.planners.rend())
                {
                    c.planners.push_back({planner, "", {}, e.line});
                    instance = c.planners.rbegin();
                }
                if (parameter == "name")
                {
                    if (e.value.empty())
                        fail(e, path, "expected a label after '" + e.key + "='");
                    instance->label = e.value;
                }
                else
                    instance->parameters.push_back({parameter, e.value, e.line, e.column, e.line, e.column});
            }
            else
                fail(e, path, "unknown section [" + e.section + "] (expected [problem], [benchmark] or [planner])");
        }
        if (!world)
            throw mechanisms::InputError(path, 0, 0, "expected 'world' (the YAML problem file) in [problem]");
        if (world->value.empty())
            fail(*world, path, "expected 'world' as the name of the YAML problem file");
        c.world = (std::filesystem::path(path).parent_path() / world->value).lexically_normal().string();
        if (std::filesystem::is_directory(c.world))
            fail(*world, path, "the world file '" + world->value + "' (" + c.world + ") is a folder, not a YAML problem file");
        if (!std::filesystem::is_regular_file(c.world))
            fail(*world, path, "the world file '" + world->value + "' (" + c.world + ") does not exist");
        if (c.planners.empty())
            throw mechanisms::InputError(path, 0, 0, "expected at least one planner in [planner] (e.g. 'rrtconnect=')");
        if (c.name.empty())
            c.name = std::filesystem::path(c.world).stem().string();
        if (c.output.empty())
            c.output = c.name + ".log";
        return c;
    }
}
