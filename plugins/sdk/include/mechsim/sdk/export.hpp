#pragma once
// Exports a plugin's descriptor function (a `const mechsim::PluginDescriptor* f() noexcept`) under
// the entry-point name the host looks for, "mechsim_plugin".
#include <boost/dll/alias.hpp>

#include "mechsim/plugin.hpp"

#define MECHSIM_EXPORT_PLUGIN(descriptorFunction) BOOST_DLL_ALIAS(descriptorFunction, mechsim_plugin)
