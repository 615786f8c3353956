#pragma once
/// @file A parallel loop over independent items on a few threads.

#include <cstddef>
#include <functional>

namespace arena {

/// Calls body(i) for every i in [0, count), on min(threads, count) threads (the calling thread among them),
/// each taking the next index. The first exception a call throws is rethrown once every thread has stopped;
/// the remaining items are then skipped.
void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& body);

}  // namespace arena
