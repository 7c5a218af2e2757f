#pragma once
// What modelDescription.xml and the FMU binary agree on beyond the component's own table.
namespace mechsim::fmi {

// DefaultExperiment, and the tolerance an FMU uses when the importer defines none: those of a
// mechsim scenario (host/README.md).
inline constexpr double kDefaultStartTime = 0.0;
inline constexpr double kDefaultStepSize = 1e-3;
inline constexpr double kDefaultTolerance = 1e-8;

// LogCategories: one per status the FMU reports, plus everything.
inline constexpr const char* kLogCategories[] = {"logStatusWarning", "logStatusDiscard", "logStatusError",
                                                 "logStatusFatal", "logAll"};

}  // namespace mechsim::fmi
