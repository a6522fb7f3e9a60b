#include "core/reason/builtin/expert_annotator.h"

#include <cmath>

#include "core/reason/builtin/geometry_text.h"

namespace cogddn::core {

Annotation annotate_expert_step(const TargetEstimate& t, const FreeSpaceProfile& fs, Action a) {
  Annotation out;
  const bool centred = std::abs(t.bearing_deg) <= 15;
  const std::string side = t.bearing_deg > 0 ? "right" : "left";
  out.description = "The " + t.category + " is " + describe_distance(t.distance_m) + " away, " +
                    describe_bearing(t.bearing_deg) + ". The floor straight ahead is clear for " +
                    describe_distance(fs.ahead_clear_m) + ".";
  switch (a) {
    case Action::MoveAhead:
      out.reasoning =
          centred ? "It is ahead and the way is open, so I step toward it."
                  : "The free path toward it runs straight on from here, so I step forward before "
                    "turning toward it.";
      break;
    case Action::RotateLeft:
    case Action::RotateRight: {
      const bool toward = (a == Action::RotateRight) == (t.bearing_deg > 0);
      out.reasoning =
          toward && !centred
              ? "It is to my " + side + ", so I turn toward it."
              : std::string("Something stands in the direct way; the shortest free path goes ") +
                    (a == Action::RotateRight ? "right" : "left") + ", so I turn there.";
      break;
    }
    case Action::LookDown:
      out.reasoning = "It sits low in my view; I look down to keep it in sight.";
      break;
    case Action::LookUp:
      out.reasoning = "It sits high in my view; I look up to keep it in sight.";
      break;
    case Action::Done:
      out.reasoning = "It is within reach and in view, so I stop and select it.";
      break;
  }
  return out;
}

}  // namespace cogddn::core
