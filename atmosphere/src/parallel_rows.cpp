#include "parallel_rows.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace atmosphere::detail {

void parallel_rows(int height, int threads,
                   const std::function<void(const std::function<int()>& next)>& rows,
                   const std::function<void(double)>& progress) {
  std::atomic<int> next_row{0};
  std::atomic<int> rows_done{0};
  // A row counts as done when its worker asks for the next one.
  const auto work = [&] {
    bool first = true;
    rows([&] {
      if (!first) ++rows_done;
      first = false;
      return next_row++;
    });
  };
  std::vector<std::thread> pool;
  const int count = std::clamp(threads, 1, std::max(1, height));
  for (int i = 0; i < count; ++i) pool.emplace_back(work);
  if (progress) {
    while (rows_done.load() < height) {
      progress(static_cast<double>(std::min(rows_done.load(), height)) / height);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    progress(1.0);
  }
  for (auto& t : pool) t.join();
}

}  // namespace atmosphere::detail
