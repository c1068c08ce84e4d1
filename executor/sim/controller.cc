// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/controller.h"

#include "executor/agent.h"

namespace biimaps::executor::sim {
namespace {

class BiimapsController : public Controller {
 public:
  BiimapsController(const GoalState& initial, BlackboardOptions options)
      : agent_(initial, options) {}

  const Blackboard& board() const override { return agent_.board(); }
  Blackboard& mutable_board() override { return agent_.board(); }
  void SetWorld(uint32_t variable, double value, double now) override {
    agent_.board().SetWorld(variable, value, now);
  }
  void Receive(const StatusReport& report, bool whole, double now) override {
    agent_.Receive(report, now, whole);
  }
  bool OperationDone(double now) override { return agent_.OperationDone(now); }
  std::optional<NodeIndex> Decide(double now, const Vec3& at) override {
    return agent_.Decide(now, at);
  }
  void Discover(const Vec3& position, double now) override {
    if (agent_.board().KnowsTargetNear(position, kSameContactMetres)) return;
    agent_.board().AddOwnTarget(position, now);
  }
  StatusReport Status() const override { return agent_.board().OwnStatus(); }
  bool Finished() const override { return agent_.Finished(); }
  void TakeLog(std::vector<LogLine>* out) override {
    std::vector<Event> events = agent_.board().TakeEvents();
    if (out == nullptr) return;
    for (const Event& e : events) {
      out->push_back(
          LogLine{e.time, agent_.self(), agent_.board().Describe(e), e});
    }
  }

 private:
  Agent agent_;
};

}  // namespace

std::unique_ptr<Controller> MakeBiimapsController(const GoalState& initial,
                                                  uint32_t self,
                                                  uint32_t vehicles,
                                                  double prediction_factor,
                                                  double broadcast_period_s,
                                                  SelectionPolicy policy) {
  BlackboardOptions options;
  options.broadcast_period_s = broadcast_period_s;
  options.same_target_radius_m = kSameContactMetres;
  options.self = self;
  options.vehicles = vehicles;
  options.predict = true;
  options.prediction_factor = prediction_factor;
  options.selection = policy;
  options.evaluation = initial.mode();
  return std::make_unique<BiimapsController>(initial, options);
}

}  // namespace biimaps::executor::sim
