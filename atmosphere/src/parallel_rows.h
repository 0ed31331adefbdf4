// Internal: the references' image loop. Rows are handed out one at a time to
// worker threads, so that each pixel is computed on one thread from its own
// ray alone and the image is the same whatever the thread count or the
// scheduling; the calling thread reports the progress meanwhile.
#pragma once

#include <functional>

namespace atmosphere::detail {

// Runs `rows(next)` on `threads` threads (at least 1, at most `height`): each
// call takes row indices from `next()` until it returns `height` or more.
// `progress`, if given, is called from the calling thread with the fraction of
// rows done every 100 ms, and with 1 at the end.
void parallel_rows(int height, int threads,
                   const std::function<void(const std::function<int()>& next)>& rows,
                   const std::function<void(double)>& progress);

}  // namespace atmosphere::detail
