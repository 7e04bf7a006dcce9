// run_shares (parallel.hpp): every share runs once, on distinct threads where it
// can, and an exception from any share reaches the caller after all have finished.
#include <atomic>
#include <chrono>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "check.hpp"
#include "impedance_transfer/parallel.hpp"

using impedance_transfer::run_shares;

namespace {

void every_share_runs_once() {
  for (int shares : {0, 1, 2, 5, 16}) {
    std::vector<std::atomic<int>> runs(static_cast<std::size_t>(shares));
    for (auto& r : runs) r = 0;
    run_shares(shares, [&](int i) { ++runs[static_cast<std::size_t>(i)]; });
    for (int i = 0; i < shares; ++i)
      CHECK(runs[static_cast<std::size_t>(i)] == 1, "shares %d: share %d ran %d times", shares, i,
            runs[static_cast<std::size_t>(i)].load());
  }
}

void share_zero_runs_on_the_caller() {
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<std::thread::id> ids(4);
  std::atomic<int> started{0};
  run_shares(4, [&](int i) {
    ids[static_cast<std::size_t>(i)] = std::this_thread::get_id();
    // All four alive at once (a finished thread's id may be given to a new one); bounded
    // so that shares run one after another fail the check below instead of hanging.
    ++started;
    for (int k = 0; k < 2000 && started < 4; ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  CHECK(ids[0] == caller, "share 0 on another thread");
  const std::set<std::thread::id> distinct(ids.begin(), ids.end());
  CHECK(distinct.size() == 4, "%zu distinct threads for 4 shares", distinct.size());
}

void exceptions_reach_the_caller() {
  for (int thrower : {0, 2}) {
    std::atomic<int> finished{0};
    std::string caught;
    try {
      run_shares(4, [&](int i) {
        if (i == thrower) throw std::invalid_argument("share " + std::to_string(i));
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        ++finished;
      });
    } catch (const std::invalid_argument& e) {
      caught = e.what();
    }
    CHECK(caught == "share " + std::to_string(thrower), "thrower %d: caught '%s'", thrower,
          caught.c_str());
    CHECK(finished == 3, "thrower %d: %d other shares finished before the rethrow", thrower,
          finished.load());
  }
}

}  // namespace

int main() {
  every_share_runs_once();
  share_zero_runs_on_the_caller();
  exceptions_reach_the_caller();
  return impedance_transfer_test::report();
}
