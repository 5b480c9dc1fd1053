#pragma once

// What an external plugin includes: it defines `void f(singularis::plugins::PluginRegistry &)`,
// which adds its parts, and exports it with SINGULARIS_PLUGIN(f).
#include <boost/dll/alias.hpp>

#include "singularis/plugins/PluginRegistry.h"

#define SINGULARIS_PLUGIN(function) BOOST_DLL_ALIAS(function, singularis_register_plugin)
