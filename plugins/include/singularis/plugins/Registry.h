#pragma once

#include <algorithm>
#include <cctype>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace singularis::plugins
{
    /** Named factories of one kind of part (planners, solvers, ...): what a YAML file or a
        benchmark config refers to by name, e.g. `planner: atlas_astar`. */
    template <typename Factory>
    class Registry
    {
    public:
        explicit Registry(std::string kind) : kind_(std::move(kind))
        {
        }

        /** Registers a factory; throws std::invalid_argument if the name is taken. */
        void add(const std::string &name, Factory factory, const std::string &description = {})
        {
            if (!entries_.emplace(name, Entry{std::move(factory), description}).second)
                throw std::invalid_argument("a " + kind_ + " named '" + name + "' is already registered");
        }

        bool has(const std::string &name) const
        {
            return entries_.count(name) != 0;
        }

        /** The registered name equal to `name` up to letter case (`rrtconnect` is RRTConnect),
            `name` itself when it is registered; empty when none is. */
        std::string match(const std::string &name) const
        {
            if (has(name))
                return name;
            const auto lower = [](std::string text) {
                std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
                return text;
            };
            for (const auto &[n, e] : entries_)
                if (lower(n) == lower(name))
                    return n;
            return {};
        }

        /** The factory of `name`; throws std::out_of_range naming the known ones. */
        const Factory &get(const std::string &name) const
        {
            const auto it = entries_.find(name);
            if (it == entries_.end())
            {
                std::string known;
                for (const auto &[n, e] : entries_)
                    known += (known.empty() ? "" : ", ") + n;
                throw std::out_of_range("unknown " + kind_ + " '" + name + "' (known: " + known + ")");
            }
            return it->second.factory;
        }

        const std::string &description(const std::string &name) const
        {
            get(name);
            return entries_.at(name).description;
        }

        /** Registered names in alphabetical order. */
        std::vector<std::string> names() const
        {
            std::vector<std::string> n;
            for (const auto &[name, e] : entries_)
                n.push_back(name);
            return n;
        }

    private:
        struct Entry
        {
            Factory factory;
            std::string description;
        };
        std::string kind_;
        std::map<std::string, Entry> entries_;
    };
}
