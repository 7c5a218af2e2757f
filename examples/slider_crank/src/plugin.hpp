#pragma once
// The slider-crank plugin descriptor (exported as "mechsim_plugin" by export.cpp).
#include "mechsim/plugin.hpp"

namespace slider_crank {

const mechsim::PluginDescriptor* descriptor() noexcept;

}  // namespace slider_crank
