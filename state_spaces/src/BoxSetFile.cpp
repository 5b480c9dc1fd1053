#include "singularis/state_spaces/BoxSetFile.h"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace singularis::state_spaces
{
    BoxSetFile readBoxSetFile(const std::string &path)
    {
        std::ifstream in(path);
        if (!in)
            throw std::runtime_error("cannot read the box set '" + path + "'");
        BoxSetFile f;
        try
        {
            const nlohmann::json j = nlohmann::json::parse(in);
            f.set = j.at("set").get<std::string>();
            f.boxes.variables = j.at("variables").get<std::vector<std::string>>();
            f.configurationVariables = j.at("system").at("configuration_variables").get<int>();
            const std::size_t n = f.boxes.variables.size();
            if (f.configurationVariables < 1 || static_cast<std::size_t>(f.configurationVariables) > n)
                throw std::runtime_error("configuration_variables out of range");
            for (const nlohmann::json &b : j.at("boxes"))
            {
                const auto lo = b.at("lo").get<std::vector<double>>(), hi = b.at("hi").get<std::vector<double>>();
                if (lo.size() != n || hi.size() != n)
                    throw std::runtime_error("a box without one interval per variable");
                solver::SolutionBox box;
                for (std::size_t i = 0; i < n; ++i)
                {
                    if (!(lo[i] <= hi[i]))
                        throw std::runtime_error("a box with lo > hi");
                    box.box.push_back({lo[i], hi[i]});
                }
                box.certified = b.value("certified", false);
                f.boxes.boxes.push_back(std::move(box));
            }
            // A file that does not say it is complete is not taken as complete.
            f.boxes.stats.complete = j.contains("stats") && j["stats"].value("complete", false);
        }
        catch (const nlohmann::json::exception &e)
        {
            throw std::runtime_error("malformed box set '" + path + "': " + e.what());
        }
        catch (const std::runtime_error &e)
        {
            throw std::runtime_error("malformed box set '" + path + "': " + e.what());
        }
        return f;
    }
}
