// libFuzzer target: the plugin parameter schema and its validator (config::ParamSchema::parse,
// then validate and defaults). The bytes up to the first NUL are the schema YAML, the rest the
// parameter values YAML validated against it. Any input must give issues or a Status error:
// never a crash, a sanitizer report, a leak or a hang.
#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "fuzz_input.hpp"
#include "orfield/config/param_schema.hpp"
#include "orfield/config/yaml_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orfield;
  const std::string_view bytes = fuzz::asBytes(data, size);
  const std::size_t nul = std::min(bytes.find(char(0)), bytes.size());
  const auto schema = config::ParamSchema::parse(std::string(bytes.substr(0, nul)), "fuzz schema");
  if (!schema) return 0;
  (void)schema.value()->defaults();
  // The values are read as every config is, by the loader (it refuses malformed YAML, repeated
  // keys and keys that are not names before any schema is consulted).
  const auto values = config::loadYamlString(
      std::string(bytes.substr(std::min(nul + 1, bytes.size()))), "fuzz values");
  if (!values) return 0;
  (void)config::issuesToStatus(schema.value()->validate(*values, "fuzz values", "params"));
  return 0;
}
