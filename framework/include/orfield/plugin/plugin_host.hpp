// PluginHost: finds plugin libraries, reads and checks their manifests, and creates configured
// instances. Search order (first match of a type wins, later ones are reported as shadowed):
//   1. <directory of the running executable>/../lib/orfield/plugins
//   2. the install prefix's lib/orfield/plugins (ORFIELD_INSTALL_PLUGIN_DIR)
//   3. each entry of the ORFIELD_PLUGIN_PATH environment variable (':'-separated)
//   4. the experiment's `plugin_paths:` (added with addSearchPath)
// A library is a file named orfield_plugin_<type>.so. Libraries stay loaded for as long as any
// object they created lives, even after the host itself is gone.
#pragma once

#include <spdlog/logger.h>

#include <atomic>
#include <deque>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "orfield/config/param_schema.hpp"
#include "orfield/core/expected.hpp"
#include "orfield/export.hpp"
#include "orfield/plugin/driver.hpp"
#include "orfield/plugin/field_source.hpp"
#include "orfield/plugin/planner.hpp"
#include "orfield/plugin/plugin_context.hpp"
#include "orfield/plugin/plugin_kind.hpp"

namespace orfield::plugin {

struct PluginInfo {
  std::filesystem::path library;
  PluginKind kind = PluginKind::kPlanner;
  std::string type;
  std::string description;
  std::string framework_version;
  std::uint32_t abi_major = 0;
  std::uint32_t abi_minor = 0;
  std::string fingerprint;
  std::string schema_yaml;
  std::shared_ptr<const config::ParamSchema> schema;
};

struct RejectedLibrary {
  std::filesystem::path library;
  core::Status reason;
};

class ORFIELD_API PluginHost {
 public:
  explicit PluginHost(std::shared_ptr<spdlog::logger> logger);
  ~PluginHost();
  PluginHost(const PluginHost&) = delete;
  PluginHost& operator=(const PluginHost&) = delete;

  // Entries 1-3 of the search order above, in order (directories that do not exist included).
  static std::vector<std::filesystem::path> defaultSearchPaths();

  // Replaces / extends the search path. scan() must be called again afterwards.
  void setSearchPaths(std::vector<std::filesystem::path> paths);
  void addSearchPath(const std::filesystem::path& path);
  const std::vector<std::filesystem::path>& searchPaths() const { return search_paths_; }

  // Loads the manifest of every plugin library in the search path (PluginInfo pointers from
  // before are invalidated). Libraries that fail (no
  // manifest, ABI or fingerprint mismatch, bad schema) are listed in rejected(); scan() itself
  // fails only when no directory of the search path can be read at all.
  core::Status scan();

  // Loads one library file and checks its manifest; the plugin becomes creatable by type.
  core::Expected<const PluginInfo*> loadLibrary(const std::filesystem::path& file);

  const std::deque<PluginInfo>& plugins() const { return plugins_; }
  const std::vector<RejectedLibrary>& rejected() const { return rejected_; }

  // The plugin of that type; the error lists the known types, the rejected libraries and the
  // directories searched.
  core::Expected<const PluginInfo*> find(std::string_view type) const;

  // Creates an instance of `type` and configures it with `context` (its params must already be
  // the effective, validated parameters; see config::Experiment).
  core::Expected<std::shared_ptr<FieldSource>> createFieldSource(std::string_view type,
                                                                 const PluginContext& context);
  core::Expected<std::shared_ptr<Planner>> createPlanner(std::string_view type,
                                                         const PluginContext& context);
  core::Expected<std::shared_ptr<Driver>> createDriver(std::string_view type,
                                                       const PluginContext& context);

  // Objects created by this host that are still alive.
  long liveInstances() const;

  const std::shared_ptr<spdlog::logger>& logger() const { return logger_; }

 private:
  struct Library;
  template <class Interface>
  core::Expected<std::shared_ptr<Interface>> create(std::string_view type, PluginKind kind,
                                                    const PluginContext& context);
  void reject(const std::filesystem::path& library, core::Status reason);

  std::shared_ptr<spdlog::logger> logger_;
  std::vector<std::filesystem::path> search_paths_;
  std::deque<PluginInfo> plugins_;  // deque: PluginInfo pointers stay valid while loading
  std::vector<RejectedLibrary> rejected_;
  std::deque<std::shared_ptr<Library>> libraries_;  // parallel to plugins_
  std::shared_ptr<std::atomic<long>> live_;
};

}  // namespace orfield::plugin
