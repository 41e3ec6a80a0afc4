#include "orfield/plugin/plugin_host.hpp"

#include <boost/dll/import.hpp>
#include <boost/dll/library_info.hpp>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <sstream>

#include "orfield/config/yaml_util.hpp"
#include "orfield/log/logging.hpp"
#include "orfield/plugin/build_fingerprint.hpp"
#include "orfield/plugin/manifest.hpp"
#include "orfield/version.hpp"

namespace fs = std::filesystem;
using orfield::core::Expected;
using orfield::core::Status;
using orfield::core::StatusCode;

namespace orfield::plugin {

struct PluginHost::Library {
  boost::dll::shared_library library;
  std::function<CreateFn> create;
  std::function<DestroyFn> destroy;
};

namespace {

constexpr std::string_view kFilePrefix = "orfield_plugin_";
constexpr std::string_view kFileSuffix = ".so";

bool isPluginFileName(const std::string& name) {
  return name.size() > kFilePrefix.size() + kFileSuffix.size() && name.starts_with(kFilePrefix) &&
         name.ends_with(kFileSuffix);
}

const char* orEmpty(const char* s) { return s ? s : ""; }

std::string abiString(std::uint32_t major, std::uint32_t minor) {
  return std::to_string(major) + "." + std::to_string(minor);
}

}  // namespace

PluginHost::PluginHost(std::shared_ptr<spdlog::logger> logger)
    : logger_(std::move(logger)),
      search_paths_(defaultSearchPaths()),
      live_(std::make_shared<std::atomic<long>>(0)) {
  if (!logger_) logger_ = log::makeLogger("orfield", spdlog::level::info);
}

PluginHost::~PluginHost() = default;

namespace {

// One spelling per directory: "a/b/", "a/./b" and "a/b" are the same search path entry.
fs::path normalDir(const fs::path& p) {
  fs::path n = p.lexically_normal();
  if (!n.has_filename() && n.has_parent_path() && n != n.root_path()) n = n.parent_path();
  return n;
}

}  // namespace

std::vector<fs::path> PluginHost::defaultSearchPaths() {
  std::vector<fs::path> paths;
  auto add = [&paths](const fs::path& p) {
    const fs::path normal = normalDir(p);
    if (std::find(paths.begin(), paths.end(), normal) == paths.end()) paths.push_back(normal);
  };
  try {
    add(fs::path(boost::dll::program_location()).parent_path() / ".." / "lib" / "orfield" /
        "plugins");
  } catch (const std::exception&) {
    // No /proc (unusual): the remaining entries still apply.
  }
  add(ORFIELD_INSTALL_PLUGIN_DIR);
  if (const char* env = std::getenv("ORFIELD_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string item;
    while (std::getline(ss, item, ':')) {
      if (!item.empty()) add(item);
    }
  }
  return paths;
}

void PluginHost::setSearchPaths(std::vector<fs::path> paths) {
  search_paths_.clear();
  for (const fs::path& p : paths) addSearchPath(p);
}

void PluginHost::addSearchPath(const fs::path& path) {
  const fs::path normal = normalDir(path);
  if (std::find(search_paths_.begin(), search_paths_.end(), normal) == search_paths_.end()) {
    search_paths_.push_back(normal);
  }
}

void PluginHost::reject(const fs::path& library, Status reason) {
  logger_->debug("rejected plugin library {}: {}", library.string(), reason.message());
  rejected_.push_back({library, std::move(reason)});
}

Status PluginHost::scan() {
  plugins_.clear();
  libraries_.clear();
  rejected_.clear();
  for (const fs::path& dir : search_paths_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
      logger_->debug("plugin directory {} does not exist, skipped", dir.string());
      continue;
    }
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.is_regular_file(ec) && isPluginFileName(entry.path().filename().string())) {
        files.push_back(entry.path());
      }
    }
    if (ec) logger_->warn("cannot list plugin directory {}: {}", dir.string(), ec.message());
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
      (void)loadLibrary(file);  // failures are recorded in rejected()
    }
  }
  logger_->debug("plugin scan: {} plugin(s), {} rejected", plugins_.size(), rejected_.size());
  return Status::ok();
}

Expected<const PluginInfo*> PluginHost::loadLibrary(const fs::path& file) {
  auto fail = [&](StatusCode code, const std::string& message) -> Expected<const PluginInfo*> {
    Status status(code, "plugin library " + file.string() + ": " + message);
    reject(file, status);
    return status;
  };
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return fail(StatusCode::kNotFound, "no such file");

  // Look for the manifest in the symbol table before running any of the library's code.
  try {
    boost::dll::library_info info(file);
    const std::vector<std::string> symbols = info.symbols();
    if (std::find(symbols.begin(), symbols.end(), kManifestSymbol) == symbols.end()) {
      return fail(StatusCode::kNotFound,
                  std::string("not an orfield plugin: it exports no '") + kManifestSymbol +
                      "'. Fix: build it with orfield_add_plugin() and one ORFIELD_REGISTER_* "
                      "macro (docs/writing-a-plugin.md)");
    }
  } catch (const std::exception& e) {
    return fail(StatusCode::kParseError, std::string("not a readable shared library: ") + e.what());
  }

  auto lib = std::make_shared<Library>();
  const OrfieldPluginManifest* m = nullptr;
  try {
    lib->library.load(file, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
    auto manifest_fn = boost::dll::import_alias<ManifestFn>(lib->library, kManifestSymbol);
    m = manifest_fn();
  } catch (const std::exception& e) {
    return fail(StatusCode::kFailedPrecondition,
                std::string("cannot be loaded: ") + e.what() +
                    ". Fix: rebuild the plugin against this orfield " ORFIELD_VERSION_STRING);
  }
  if (m == nullptr) return fail(StatusCode::kInternal, "its manifest function returned null");

  // The ABI numbers are the only fields read before the ABI is known to match.
  if (m->abi_major != ORFIELD_ABI_MAJOR || m->abi_minor > ORFIELD_ABI_MINOR) {
    return fail(StatusCode::kAbiMismatch,
                "plugin ABI " + abiString(m->abi_major, m->abi_minor) + ", host ABI " +
                    abiString(ORFIELD_ABI_MAJOR, ORFIELD_ABI_MINOR) + " (orfield " +
                    ORFIELD_VERSION_STRING + "). Fix: rebuild the plugin against orfield " +
                    ORFIELD_VERSION_STRING + " (find_package(orfield " +
                    std::to_string(ORFIELD_VERSION_MAJOR) + "." +
                    std::to_string(ORFIELD_VERSION_MINOR) + "))");
  }

  const std::string fingerprint = orEmpty(m->fingerprint);
  const FingerprintComparison cmp = compareFingerprints(hostBuildFingerprint(), fingerprint);
  if (!cmp.conflicts.empty()) {
    std::string list;
    for (const std::string& c : cmp.conflicts) list += (list.empty() ? "" : "; ") + c;
    return fail(
        StatusCode::kAbiMismatch,
        "build fingerprint mismatch (" + list + ").\n  host:   " + hostBuildFingerprint() +
            "\n  plugin: " + fingerprint +
            "\n  Fix: rebuild the plugin with the host's compiler, Eigen and Boost, "
            "without CPU-specific -march flags and without redefining EIGEN_MAX_ALIGN_BYTES "
            "(orfield_add_plugin() sets the right flags)");
  }
  for (const std::string& w : cmp.warnings) {
    logger_->warn("plugin library {}: fingerprint differs in a compatible way ({})", file.string(),
                  w);
  }

  PluginInfo info;
  info.library = file;
  info.type = orEmpty(m->type);
  info.description = orEmpty(m->description);
  info.framework_version = orEmpty(m->framework_version);
  info.abi_major = m->abi_major;
  info.abi_minor = m->abi_minor;
  info.fingerprint = fingerprint;
  info.schema_yaml = orEmpty(m->schema_yaml);
  const auto kind = parsePluginKind(orEmpty(m->kind));
  if (!kind) {
    return fail(StatusCode::kInvalidArgument, std::string("manifest kind '") + orEmpty(m->kind) +
                                                  "' is not one of field_source, planner, driver");
  }
  info.kind = *kind;
  if (info.type.empty()) return fail(StatusCode::kInvalidArgument, "manifest has an empty type");
  if (file.filename().string() != std::string(kFilePrefix) + info.type + std::string(kFileSuffix)) {
    logger_->warn("plugin library {} registers type '{}' (expected file name {}{}{})",
                  file.string(), info.type, kFilePrefix, info.type, kFileSuffix);
  }
  auto schema = config::ParamSchema::parse(info.schema_yaml, file.string() + " (schema)");
  if (!schema) return fail(StatusCode::kInvalidArgument, schema.status().message());
  info.schema = schema.value();

  for (const PluginInfo& existing : plugins_) {
    if (existing.type == info.type) {
      return fail(StatusCode::kFailedPrecondition, "type '" + info.type + "' is shadowed by " +
                                                       existing.library.string() +
                                                       " (earlier in the search path)");
    }
  }

  try {
    lib->create = boost::dll::import_alias<CreateFn>(lib->library, kCreateSymbol);
    lib->destroy = boost::dll::import_alias<DestroyFn>(lib->library, kDestroySymbol);
  } catch (const std::exception& e) {
    return fail(StatusCode::kNotFound,
                std::string("manifest present but create/destroy missing: ") + e.what());
  }

  plugins_.push_back(std::move(info));
  libraries_.push_back(std::move(lib));
  logger_->debug("loaded plugin '{}' ({}) from {}", plugins_.back().type,
                 pluginKindName(plugins_.back().kind), file.string());
  return &plugins_.back();
}

Expected<const PluginInfo*> PluginHost::find(std::string_view type) const {
  for (const PluginInfo& info : plugins_) {
    if (info.type == type) return &info;
  }
  std::string message = "unknown plugin type '" + std::string(type) + "'.";
  const PluginInfo* closest = nullptr;
  std::size_t best = 3;  // suggest only close matches
  for (const PluginInfo& info : plugins_) {
    const std::size_t d = config::editDistance(std::string(type), info.type);
    if (d < best) best = d, closest = &info;
  }
  if (closest) message += " Did you mean '" + closest->type + "'?";
  message += "\n  known types:";
  if (plugins_.empty()) message += " (none)";
  for (const PluginInfo& info : plugins_) {
    message += " " + info.type + " (" + std::string(pluginKindName(info.kind)) + ")";
  }
  message += "\n  searched:";
  for (const fs::path& dir : search_paths_) {
    std::error_code ec;
    message += " " + dir.string() + (fs::is_directory(dir, ec) ? "" : " (missing)");
  }
  for (const RejectedLibrary& r : rejected_) {
    message += "\n  rejected: " + r.reason.message();
  }
  return Status(StatusCode::kNotFound, message);
}

template <class Interface>
Expected<std::shared_ptr<Interface>> PluginHost::create(std::string_view type, PluginKind kind,
                                                        const PluginContext& context) {
  auto found = find(type);
  if (!found) return found.status();
  const PluginInfo* info = found.value();
  if (info->kind != kind) {
    return Status(StatusCode::kInvalidArgument, "plugin '" + info->type + "' is a " +
                                                    std::string(pluginKindName(info->kind)) +
                                                    ", not a " + std::string(pluginKindName(kind)));
  }
  std::shared_ptr<Library> lib;
  for (std::size_t i = 0; i < plugins_.size(); ++i) {
    if (&plugins_[i] == info) lib = libraries_[i];
  }
  std::string error;
  void* raw = lib->create(&error);
  if (raw == nullptr) {
    return Status(StatusCode::kInternal,
                  "creating '" + info->type + "' from " + info->library.string() + ": " + error);
  }
  ++*live_;
  // The deleter owns the library: it stays loaded until the last object it made is gone.
  std::shared_ptr<Interface> object(static_cast<Interface*>(raw),
                                    [lib, live = live_](Interface* p) {
                                      lib->destroy(static_cast<void*>(p));
                                      --*live;
                                    });
  PluginContext ctx = context;
  if (ctx.type.empty()) ctx.type = info->type;
  if (ctx.id.empty()) ctx.id = info->type;
  if (!ctx.logger) ctx.logger = log::childLogger(logger_, ctx.id);
  if (!ctx.params || ctx.params.IsNull()) ctx.params = info->schema->defaults();
  Status status = object->configure(ctx);
  if (!status.isOk()) {
    return status.withContext("configuring '" + ctx.id + "' (plugin " + info->type + ")");
  }
  return object;
}

Expected<std::shared_ptr<FieldSource>> PluginHost::createFieldSource(std::string_view type,
                                                                     const PluginContext& context) {
  return create<FieldSource>(type, PluginKind::kFieldSource, context);
}

Expected<std::shared_ptr<Planner>> PluginHost::createPlanner(std::string_view type,
                                                             const PluginContext& context) {
  return create<Planner>(type, PluginKind::kPlanner, context);
}

Expected<std::shared_ptr<Driver>> PluginHost::createDriver(std::string_view type,
                                                           const PluginContext& context) {
  return create<Driver>(type, PluginKind::kDriver, context);
}

long PluginHost::liveInstances() const { return live_->load(); }

}  // namespace orfield::plugin
