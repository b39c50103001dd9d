#pragma once
// Between forcedist's instances and solutions and the DDS messages (internal
// to the transport). After setup nothing here allocates for messages of the
// stack's own sizes.
#include <string>

#include "forcedist/stack.hpp"
#include "forcedistPubSubTypes.h"

namespace forcedist::transports {

/// Sizes a solution message for `program` (contact names, vertex forces, torques).
void prepareSolutionMessage(const Program& program, forcedist::msg::Solution& message);

/// Writes `solution` into `message` (prepared for the same program).
void toMessage(const Program& program, const Solution& solution, forcedist::msg::Solution& message);

/// Makes `request` the stack's next instance: its wrench (or, with a robot,
/// its state and accelerations), its contacts' poses (without a robot) and
/// their active flags (contact switching). Returns false with `reason` (static
/// text or the stack's names), and changes no contact, when the request is
/// malformed: NaN or Inf, an unknown contact, active = false for a contact
/// that is not switchable, wrong sizes, a rotation or quaternion that is not
/// one, a robot state for a stack without a robot or the reverse.
class RequestApplier {
 public:
  explicit RequestApplier(Stack& stack);
  bool apply(const forcedist::msg::Request& request, std::string& reason);

 private:
  bool checkContacts(const forcedist::msg::Request& request, std::string& reason) const;
  void applyContacts(const forcedist::msg::Request& request);
  bool applyRobotState(const forcedist::msg::Request& request, std::string& reason);
  bool applyWrench(const forcedist::msg::Request& request, std::string& reason);

  Stack& stack_;
  RobotState state_;
  RobotAcceleration acceleration_;
};

}  // namespace forcedist::transports
