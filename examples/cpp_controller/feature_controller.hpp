// A feature-tracking controller in the shape of a ros2_control controller, without ROS:
// configured and activated outside the real-time loop (where it may allocate and throw),
// then update(time, period) once per control period, which neither allocates nor throws.
//
// update() samples the target profile phi(t) at `time`, runs one step of the eq. (18)
// tracker (impedance_transfer/tracker.hpp) from the command it sent last, and writes the
// next command to its command interfaces (the motor set points of the robot's S actuators).
// It reads the joint positions from its state interfaces for the diagnostics only: eq. (18)
// drives the equilibrium and stiffness set by the commands, not the joint.
//
// Every update is logged into buffers sized at construction: the tracker step's time, the
// normalised feature error (target - phi) / range, the joint position against the commanded
// equilibrium q0, and the tracker's status flags. Statistics are computed after the loop.
#pragma once

#include <time.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "impedance_transfer/tracker.hpp"
#include "target_profile.hpp"

namespace controller {

// controller_interface::return_type of ros2_control.
enum class return_type { OK, ERROR };

// What a controller manager needs of a controller (ros2_control's ControllerInterface,
// reduced to the real-time part).
class ControllerInterface {
 public:
  virtual ~ControllerInterface() = default;
  virtual const std::string& name() const = 0;
  virtual return_type on_activate() = 0;
  // One control period: `time` since activation and `period` since the last update [s].
  virtual return_type update(double time, double period) noexcept = 0;
};

inline long long monotonic_ns() noexcept {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

// The log of one controller, preallocated for `capacity` updates.
struct UpdateLog {
  int num_features = 0, joints = 0;
  std::size_t size = 0, capacity = 0, dropped = 0;
  std::vector<double> time, step_ns, update_ns;
  std::vector<double> error;      // size x num_features, normalised target - phi
  std::vector<double> joint_lag;  // size x joints, (q - q0) / range of q0
  std::vector<unsigned> status;
  std::vector<int> newton;  // Newton steps of the equilibrium solve (the step's work)
  long errors = 0;          // updates that returned ERROR

  void reserve(std::size_t n, int nf, int p) {
    capacity = n, num_features = nf, joints = p;
    time.assign(n, 0.0), step_ns.assign(n, 0.0), update_ns.assign(n, 0.0);
    error.assign(n * nf, 0.0), joint_lag.assign(n * p, 0.0), status.assign(n, 0u);
    newton.assign(n, 0);
    size = dropped = 0;
    errors = 0;
  }
};

template <class Plant>
class FeatureTrackingController final : public ControllerInterface {
 public:
  using Tracker = impedance_transfer::Tracker<Plant>;
  static constexpr int P = Plant::P, S = Plant::S, NF = Tracker::NF;
  using CommandVec = typename Tracker::CommandVec;
  using FeatureVec = typename Tracker::FeatureVec;

  // Configuration (may throw): the tracker on the plant's admissible feature ranges, the
  // profile, and a log of `log_capacity` updates.
  FeatureTrackingController(const Plant& plant, TargetProfile<NF> profile,
                            const impedance_transfer::TrackerSettings& settings,
                            std::size_t log_capacity)
      : name_(Plant::kName),
        ranges_(impedance_transfer::compute_ranges(plant)),
        tracker_(plant, ranges_, settings),
        profile_(std::move(profile)) {
    log_.reserve(log_capacity, NF, P);
  }

  // The hardware's interfaces: S command doubles written, P joint positions read.
  void assign_interfaces(double* commands, const double* joint_positions) {
    commands_ = commands;
    joint_positions_ = joint_positions;
  }

  const std::string& name() const override { return name_; }
  const UpdateLog& log() const { return log_; }
  const impedance_transfer::FeatureRanges<P>& ranges() const { return ranges_; }
  const TargetProfile<NF>& profile() const { return profile_; }

  // Starts from the command the hardware holds now (a full equilibrium solve).
  return_type on_activate() override {
    if (commands_ == nullptr || joint_positions_ == nullptr) return return_type::ERROR;
    for (int i = 0; i < S; ++i) u_[i] = commands_[i];
    if (!u_.allFinite()) return return_type::ERROR;
    tracker_.reset(u_);
    log_.size = log_.dropped = 0;
    log_.errors = 0;
    active_ = true;
    return return_type::OK;
  }

  return_type update(double time, double period) noexcept override {
    if (!active_) return return_type::ERROR;  // not activated: no interfaces to write
    const long long t_start = monotonic_ns();
    (void)period;  // eq. (18) integrates at the tracker's dt (the nominal period)
    profile_.sample(time, &target_);
    const long long t0 = monotonic_ns();
    const unsigned status = tracker_.step(u_, target_, &u_next_, &info_);
    const long long t1 = monotonic_ns();
    u_ = u_next_;
    for (int i = 0; i < S; ++i) commands_[i] = u_[i];
    using namespace impedance_transfer;
    constexpr unsigned kFailed = kTrackerNonFiniteTarget | kTrackerNonFiniteCommand |
                                 kTrackerNonFiniteImpedance | kTrackerNonFiniteStep;
    const return_type rc = (status & kFailed) ? return_type::ERROR : return_type::OK;
    if (rc == return_type::ERROR) ++log_.errors;
    if (log_.size < log_.capacity) {
      const std::size_t k = log_.size++;
      log_.time[k] = time;
      log_.step_ns[k] = static_cast<double>(t1 - t0);
      log_.status[k] = status;
      log_.newton[k] = info_.newton_iterations;
      for (int f = 0; f < NF; ++f) log_.error[k * NF + f] = info_.error[f];
      for (int j = 0; j < P; ++j) {
        const double span = ranges_.upper[j] - ranges_.lower[j];
        log_.joint_lag[k * P + j] = (joint_positions_[j] - info_.phi[j]) / span;
      }
      log_.update_ns[k] = static_cast<double>(monotonic_ns() - t_start);
    } else {
      ++log_.dropped;
    }
    return rc;
  }

 private:
  std::string name_;
  impedance_transfer::FeatureRanges<P> ranges_;
  Tracker tracker_;
  TargetProfile<NF> profile_;
  double* commands_ = nullptr;
  const double* joint_positions_ = nullptr;
  CommandVec u_ = CommandVec::Zero(), u_next_ = CommandVec::Zero();
  FeatureVec target_ = FeatureVec::Zero();
  typename Tracker::Info info_;
  UpdateLog log_;
  bool active_ = false;
};

}  // namespace controller
