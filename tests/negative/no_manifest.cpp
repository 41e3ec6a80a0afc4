// A shared library that is not an orfield plugin: it exports a symbol, but no manifest.
extern "C" __attribute__((visibility("default"))) int orfield_negative_not_a_plugin() { return 42; }
