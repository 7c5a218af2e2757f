// The one exported symbol of the plugin: the host looks up "mechsim_plugin" and calls it.
#include "mechsim/sdk/export.hpp"
#include "plugin.hpp"

MECHSIM_EXPORT_PLUGIN(slider_crank::descriptor)
