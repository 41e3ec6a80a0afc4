// Symbol visibility for the framework library. Everything is built with -fvisibility=hidden;
// ORFIELD_API marks the classes and functions that plugins and the CLI may use.
#pragma once

#define ORFIELD_API [[gnu::visibility("default")]]
