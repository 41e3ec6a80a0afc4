// Shared fixtures of the conformance battery: the list of plugin types this build produces, a
// host scanned once on the build's plugin directory, default contexts and a synthetic frame.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "orfield/core/observation.hpp"
#include "orfield/plugin/plugin_host.hpp"

namespace orfield::conformance {

// Every plugin type built by this build tree (from CMake), sorted.
std::vector<std::string> builtPluginTypes();

// Those of one kind (reads the manifests).
std::vector<std::string> builtPluginTypes(plugin::PluginKind kind);

// A host that has scanned the build's plugin directory (shared by all tests).
plugin::PluginHost& host();

// The plugin's info; fails the test when the type is missing.
const plugin::PluginInfo& info(const std::string& type);

// A context with the plugin's defaults as parameters.
plugin::PluginContext defaultContext(const std::string& type);

// True when the plugin declares a required parameter (it cannot run on defaults alone).
bool hasRequiredParams(const std::string& type);

// A 400 x 400 (0.16 m) observation of a straight road ahead: empty BEV, no scan, a straight
// route window along +x and free space on a 7 m wide strip.
core::Observation straightRoadObservation();

// gtest parameter names must be alphanumeric.
std::string testName(const ::testing::TestParamInfo<std::string>& info);

}  // namespace orfield::conformance
