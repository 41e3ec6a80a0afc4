// `orfield plugins list|info|check`: what the plugin host finds, one plugin's schema and
// defaults, and the conformance checks (pipeline/tools/plugin_check.hpp) run on one plugin.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <iomanip>
#include <iostream>

#include "command.hpp"
#include "orfield/config/yaml_util.hpp"
#include "orfield/pipeline/tools/plugin_check.hpp"

namespace orfield::cli {
namespace {

std::string rangeOf(const config::ParamSpec& p) {
  std::string out;
  if (p.min || p.max) {
    auto num = [](double v) {
      std::ostringstream s;
      s << v;
      return s.str();
    };
    out = "[" + (p.min ? num(*p.min) : std::string("-inf")) + ", " +
          (p.max ? num(*p.max) : std::string("inf")) + "]";
  }
  if (!p.enum_values.empty()) {
    for (const std::string& e : p.enum_values) out += (out.empty() ? "" : "|") + e;
  }
  return out;
}

std::string yamlInline(const YAML::Node& node) {
  if (!node) return "";
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

void printParams(const config::ParamSchema& schema, const std::string& prefix) {
  for (const config::ParamSpec& p : schema.params) {
    std::string type = config::paramTypeName(p.type);
    if (p.type == config::ParamType::kList)
      type += "<" + std::string(config::paramTypeName(p.item_type)) + ">";
    std::cout << "  " << std::left << std::setw(28) << (prefix + p.name) << std::setw(14) << type
              << std::setw(18)
              << (p.required ? std::string("(required)") : yamlInline(p.default_value))
              << std::setw(20) << rangeOf(p) << p.description << "\n";
    if (p.nested) printParams(*p.nested, prefix + p.name + ".");
  }
}

struct CheckArgs {
  std::string type;
  std::vector<std::string> params;  // KEY=VALUE, VALUE read as YAML
  int frames = 50;
};

void runCheck(const CheckArgs& args, GlobalOptions& options) {
  auto host = makeHost(options, makeCliLogger(options));
  (void)host->scan();
  pipeline::PluginCheckOptions check;
  check.params = YAML::Node(YAML::NodeType::Map);
  for (const std::string& kv : args.params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "orfield plugins check: --param '" << kv << "' is not KEY=VALUE\n";
      throw Exit{2};
    }
    auto value = config::loadYamlString(kv.substr(eq + 1), "--param " + kv.substr(0, eq));
    if (!value) {
      std::cerr << "orfield plugins check: " << value.status().message() << "\n";
      throw Exit{2};
    }
    check.params[kv.substr(0, eq)] = value.value();
  }
  check.config_dir = std::filesystem::current_path();
  check.max_frames = args.frames;
  auto report = pipeline::checkPlugin(*host, args.type, check);
  if (!report) {
    std::cerr << "orfield plugins check: " << report.status().message() << "\n";
    throw Exit{1};
  }
  std::cout << args.type << " (" << plugin::pluginKindName(report->kind) << ")\n";
  for (const auto& c : report->checks) {
    std::cout << (c.passed ? "  PASS " : "  FAIL ") << c.name << (c.passed ? "" : ": " + c.detail)
              << "\n";
  }
  const int failed = report->failed();
  std::cout << (failed == 0 ? "OK" : "FAILED") << ": " << report->checks.size() - failed << " of "
            << report->checks.size() << " checks passed\n";
  if (failed > 0) throw Exit{1};
}

void setup(CLI::App& app, GlobalOptions& options) {
  auto* plugins =
      app.add_subcommand("plugins", "List the plugins found, or show one plugin's schema");
  plugins->require_subcommand(1);
  plugins->footer(
      "Examples:\n"
      "  orfield plugins list\n"
      "  orfield plugins info field_rrt_star\n"
      "  orfield plugins check field_bezier\n"
      "See `orfield plugins list --help`, `orfield plugins info --help` and\n"
      "`orfield plugins check --help`.");

  auto* list = plugins->add_subcommand("list", "List every plugin found on the search path");
  list->footer(
      "Examples:\n"
      "  orfield plugins list\n"
      "  orfield --plugin-path ~/my_plugins/build plugins list\n"
      "  ORFIELD_PLUGIN_PATH=/opt/plugins orfield plugins list\n"
      "Search order: <exe>/../lib/orfield/plugins, the install prefix, ORFIELD_PLUGIN_PATH, "
      "--plugin-path.");
  list->callback([&options] {
    auto host = makeHost(options, makeCliLogger(options));
    (void)host->scan();
    std::cout << std::left << std::setw(14) << "KIND" << std::setw(18) << "TYPE" << std::setw(9)
              << "VERSION"
              << "LIBRARY\n";
    for (const auto& info : host->plugins()) {
      std::cout << std::setw(14) << plugin::pluginKindName(info.kind) << std::setw(18) << info.type
                << std::setw(9) << info.framework_version << info.library.string() << "\n"
                << std::setw(41) << "" << info.description << "\n";
    }
    if (host->plugins().empty()) std::cout << "(no plugins found)\n";
    for (const auto& r : host->rejected()) {
      std::cout << "rejected: " << r.reason.message() << "\n";
    }
    std::cout << "searched:";
    for (const auto& p : host->searchPaths()) std::cout << " " << p.string();
    std::cout << "\n";
  });

  auto* info =
      plugins->add_subcommand("info", "Show a plugin's manifest, parameter schema and defaults");
  auto type = std::make_shared<std::string>();
  info->add_option("TYPE", *type, "Plugin type, as in `plugins list`")->required();
  info->footer(
      "Examples:\n"
      "  orfield plugins info field_rrt_star\n"
      "  ORFIELD_PLUGIN_PATH=~/my_planner/build orfield plugins info my_planner");
  info->callback([&options, type] {
    auto host = makeHost(options, makeCliLogger(options));
    (void)host->scan();
    auto found = host->find(*type);
    if (!found) {
      std::cerr << "orfield plugins info: " << found.status().message() << "\n";
      throw Exit{1};
    }
    const plugin::PluginInfo& p = *found.value();
    std::cout << "type:        " << p.type << "\n"
              << "kind:        " << plugin::pluginKindName(p.kind) << "\n"
              << "description: " << p.description << "\n"
              << "version:     " << p.framework_version << " (ABI " << p.abi_major << "."
              << p.abi_minor << ")\n"
              << "library:     " << p.library.string() << "\n"
              << "fingerprint: " << p.fingerprint << "\n\n"
              << "parameters:\n  " << std::left << std::setw(28) << "NAME" << std::setw(14)
              << "TYPE" << std::setw(18) << "DEFAULT" << std::setw(20) << "RANGE"
              << "DESCRIPTION\n";
    printParams(*p.schema, "");
    YAML::Emitter defaults;
    defaults << p.schema->defaults();
    std::cout << "\ndefaults (YAML):\n" << defaults.c_str() << "\n";
  });

  auto* check = plugins->add_subcommand(
      "check", "Run the conformance checks on one plugin found on the search path");
  auto args = std::make_shared<CheckArgs>();
  check->add_option("TYPE", args->type, "Plugin type, as in `plugins list`")->required();
  check->add_option("--param", args->params,
                    "KEY=VALUE over the schema's defaults (VALUE read as YAML); repeatable");
  check->add_option("--frames", args->frames, "Drivers: frames read at most")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  check->footer(
      "Examples:\n"
      "  orfield plugins check field_bezier\n"
      "  ORFIELD_PLUGIN_PATH=~/my_planner/build orfield plugins check my_planner\n"
      "  orfield plugins check replay --param root=/data/kitti --param max_frames=4\n"
      "Field sources, planners and drivers get the checks of the conformance battery\n"
      "(docs/writing-a-plugin.md). Exit 0 every check passed, 1 a check failed or no such plugin.");
  check->callback([&options, args] { runCheck(*args, options); });
}

}  // namespace
ORFIELD_CLI_COMMAND("plugins", setup);
}  // namespace orfield::cli
