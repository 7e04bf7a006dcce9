// Independent shares of work on threads: the calling thread runs share 0 and one
// std::thread each of the others. An exception thrown in any share is rethrown on
// the calling thread once every share has finished (escaping a worker thread it
// would end the process, and with it the Python interpreter). A share whose thread
// cannot be started runs on the calling thread instead, so the work is always done.
#pragma once

#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace impedance_transfer {

// Calls share(i) once for every i in [0, shares), concurrently.
template <class F>
void run_shares(int shares, F&& share) {
  std::exception_ptr error;
  std::mutex error_mutex;
  auto guarded = [&](int i) {
    try {
      share(i);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  std::vector<int> here;  // shares whose thread could not be started
  if (shares > 1) {
    pool.reserve(static_cast<std::size_t>(shares - 1));
    here.reserve(static_cast<std::size_t>(shares - 1));
  }
  for (int i = 1; i < shares; ++i) {
    try {
      pool.emplace_back(guarded, i);
    } catch (...) {
      here.push_back(i);
    }
  }
  if (shares > 0) guarded(0);
  for (int i : here) guarded(i);
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace impedance_transfer
