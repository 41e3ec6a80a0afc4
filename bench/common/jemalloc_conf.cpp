// Linked into the benchmarks that link jemalloc: the CLI's jemalloc setting (apps/orfield/main.cpp:
// keep freed pages, no decay), so that those benchmarks time what the CLI does.
extern "C" {
[[gnu::visibility("default")]] const char* malloc_conf = "dirty_decay_ms:-1,muzzy_decay_ms:-1";
}
