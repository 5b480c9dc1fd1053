#include "singularis/plugins/PluginRegistry.h"

#include <filesystem>
#include <sstream>

#include <boost/dll/shared_library.hpp>

namespace singularis::plugins
{
    PluginRegistry::PluginRegistry() = default;
    PluginRegistry::~PluginRegistry() = default;
    PluginRegistry::PluginRegistry(PluginRegistry &&) noexcept = default;
    PluginRegistry &PluginRegistry::operator=(PluginRegistry &&) noexcept = default;

    void PluginRegistry::loadPlugins(const std::string &directory)
    {
        std::error_code ec;
        if (!std::filesystem::is_directory(directory, ec))
            throw std::runtime_error("plugin directory '" + directory + "' does not exist");
        std::vector<std::filesystem::path> files;
        for (const auto &entry : std::filesystem::directory_iterator(directory))
            if (entry.is_regular_file() && entry.path().extension() == ".so")
                files.push_back(entry.path());
        std::sort(files.begin(), files.end());  // deterministic registration order
        for (const auto &file : files)
        {
            auto library = std::make_unique<boost::dll::shared_library>();
            try
            {
                library->load(file.string());
            }
            catch (const std::exception &e)
            {
                throw std::runtime_error("cannot load plugin '" + file.string() + "': " + e.what());
            }
            if (!library->has("singularis_register_plugin"))
                throw std::runtime_error("'" + file.string() + "' is not a Singularis plugin (no SINGULARIS_PLUGIN)");
            auto &registerPlugin = library->get_alias<void(PluginRegistry &)>("singularis_register_plugin");
            libraries_.push_back(std::move(library));
            registerPlugin(*this);
        }
    }

    void PluginRegistry::loadPluginPath(const std::string &path)
    {
        std::stringstream items(path);
        std::string directory;
        while (std::getline(items, directory, ':'))
            if (!directory.empty())
                loadPlugins(directory);
    }
}
