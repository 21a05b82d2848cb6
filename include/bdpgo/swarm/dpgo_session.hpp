// One robot's side of a DPGO session over a transport: DGS in synchronous rounds, then, for ASAPP,
// asynchronous gradient steps from DGS's result (as the paper initializes ASAPP).
//
// Rounds. The robots that own poses take turns in an order grown from the robot holding the
// gauge anchor, the robot with the most edges to those before it next (as in-process DGS orders
// its blocks). In sweep t a robot steps once it has the sweep-t values of its neighbours earlier
// in the order and everyone's sweep t−1 result: Gauss–Seidel in that order, in which robots that
// share no separator step at the same time. With flagged initialization a block steps only
// once a neighbour block that stepped in the stage ties it down, so the first sweep spreads out
// from the anchor as in-process. Each step's boundary values and change are broadcast;
// after every sweep each robot sees every change and so takes the same stop decision (both
// stages: change ≤ threshold after the second sweep, or the sweep limit). Between the stages the
// robots exchange their projected rotations, so both sides of a separator linearize alike.
//
// Faults. A robot kept waiting sends its last values again every `resend_s`, which repairs lost
// messages (the others ignore copies they have). It waits at most `round_timeout_s` for a value,
// then goes on with the last copy it has; a robot that misses `absent_after` rounds in a row is
// no longer waited for, until it is heard from again. A robot that sees another already in a
// later stage ends its own stage. So a robot
// that vanishes, or a lost message, delays a session but never stops it.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <bdpgo/core/costs.hpp>
#include <bdpgo/swarm/keyframe_store.hpp>
#include <bdpgo/swarm/messages.hpp>

namespace bdpgo::swarm {

struct SessionOptions {
  int max_iterations = 100;  // sweeps per DGS stage
  // Change thresholds of the stages. Tighter than the paper's 0.1: sessions start warm from the
  // last result, and at 0.1 they stop after a sweep or two, far from the optimum (Intel in the
  // simulator: 28 % above F* at 0.1, 0.2 % at 0.01).
  double rotation_threshold = 0.01;
  double pose_threshold = 0.01;
  double relaxation = 1.0;
  bool flagged_initialization = true;
  // Information weights: the agent's estimate is the chordal optimum's, which its reports are
  // measured against (the paper's unit weights remain for the benchmark protocol).
  ChordalWeighting weighting = ChordalWeighting::kSeSync;
  double round_timeout_s = 1.0;
  int absent_after = 3;
  // A robot kept waiting this long sends its last values again (they may have been lost).
  double resend_s = 0.15;
  // ASAPP after DGS: simulated or wall seconds of steps, steps per tick (each tick sends once).
  double asapp_duration_s = 2.0;
  int asapp_steps_per_tick = 5;
  double asapp_step_scale = 0.5;
  [[nodiscard]] Status Validate() const;
};

struct SessionStatistics {
  int rotation_iterations = 0;
  int pose_iterations = 0;
  int asapp_iterations = 0;
  std::size_t timeouts = 0;        // waits that ended without every value
  std::size_t absent_robots = 0;   // members given up on
  std::size_t ignored_values = 0;  // shared values for poses the sender does not own
};

template <int D>
class DpgoSession {
 public:
  using Broadcast = std::function<void(Payload<D>)>;

  // Fails if the local problem cannot be set up (a partition that does not match the graph).
  static Result<std::unique_ptr<DpgoSession>> Create(const DpgoStart& start,
                                                     RobotId self,
                                                     SessionGraph<D> graph,
                                                     const SessionOptions& options,
                                                     Broadcast broadcast,
                                                     double now);
  ~DpgoSession();

  [[nodiscard]] std::uint64_t id() const;
  // Keyframes in the session's graph.
  [[nodiscard]] std::size_t keyframes() const;
  void OnShare(RobotId sender, const PoseShare<D>& share, double now);
  // A member finished: its values are final. One that declined or failed is treated as gone.
  void OnDone(RobotId sender, bool declined, double now);
  // Timeouts and ASAPP steps; call on every tick.
  void Tick(double now);

  [[nodiscard]] bool done() const;
  // Every other robot with poses has been heard from in this session (or given up on).
  [[nodiscard]] bool HeardFromEveryone() const;
  // Why the session ended early for this robot (a singular local system), if it did.
  [[nodiscard]] const std::optional<std::string>& failure() const;
  // The own poses at the end (the start values if it failed), as sent in DpgoDone.
  [[nodiscard]] const DpgoDone<D>& result() const;
  [[nodiscard]] const SessionStatistics& statistics() const;

 private:
  struct State;
  explicit DpgoSession(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace bdpgo::swarm
