/// @file
/// How the command line's process keeps its heap.
#pragma once

namespace cdf::app {

/// Keeps freed memory in the heap for the next phase, and backs the heap's first part with
/// transparent huge pages. Call once, first thing in main.
void keep_heap_warm();

}  // namespace cdf::app
