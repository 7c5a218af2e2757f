mechsim_add_gtest(NAME sdk_unit_tests SOURCES component_base_test.cpp factory_test.cpp ggl_dae_model_test.cpp LINK mechsim::plugin_sdk)
