// `orfield plugins list|info`: what the plugin host finds, and one plugin's schema and defaults.
#include <yaml-cpp/yaml.h>

#include <iomanip>
#include <iostream>

#include "command.hpp"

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

void setup(CLI::App& app, GlobalOptions& options) {
  auto* plugins =
      app.add_subcommand("plugins", "List the plugins found, or show one plugin's schema");
  plugins->require_subcommand(1);
  plugins->footer(
      "Examples:\n"
      "  orfield plugins list\n"
      "  orfield plugins info field_rrt_star\n"
      "See `orfield plugins list --help` and `orfield plugins info --help`.");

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
      "  orfield plugins info template\n"
      "  orfield plugins info field_rrt_star");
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
}

}  // namespace
ORFIELD_CLI_COMMAND("plugins", setup);
}  // namespace orfield::cli
