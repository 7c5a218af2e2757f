# Unit tests of models/core: rotations, the quintic profile, the IDA wrapper and the GGL form.
mechsim_add_gtest(NAME core_unit_tests
  SOURCES rotations_test.cpp rotation_rates_test.cpp quintic_profile_test.cpp
          dae_integrator_test.cpp eigen_dense_lu_test.cpp pendulum_test.cpp jump_continuation_test.cpp
  LINK mechsim::core SUNDIALS::sunmatrixdense_shared SUNDIALS::nvecserial_shared)
