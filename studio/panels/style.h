// Colours and small text helpers the panels share, so a process or a state looks the same
// in every panel.
#pragma once

#include <imgui.h>

#include <string>

#include "core/loop/step_record.h"

namespace cogddn::studio {

inline constexpr ImU32 kColourMatched = IM_COL32(60, 230, 90, 255);
inline constexpr ImU32 kColourDetection = IM_COL32(255, 196, 40, 255);
inline constexpr ImU32 kColourDoneBox = IM_COL32(255, 70, 220, 255);
inline constexpr ImU32 kColourPicked = IM_COL32(60, 220, 255, 255);
inline constexpr ImU32 kColourTruePositive = IM_COL32(60, 210, 90, 255);
inline constexpr ImU32 kColourFalsePositive = IM_COL32(235, 60, 60, 255);
inline constexpr ImU32 kColourMiss = IM_COL32(255, 150, 30, 255);
inline const ImVec4 kTextMuted{0.62f, 0.66f, 0.72f, 1.f};
inline const ImVec4 kTextLabel{0.55f, 0.78f, 1.f, 1.f};
inline const ImVec4 kTextWarning{1.f, 0.72f, 0.3f, 1.f};
inline const ImVec4 kTextError{1.f, 0.42f, 0.42f, 1.f};
inline const ImVec4 kTextGood{0.45f, 0.9f, 0.5f, 1.f};

// Explore blue, exploit green, reflect red, manual grey; queued steps a shade lighter.
ImU32 process_colour(core::StepProcess process);
// "label  text", the label coloured, the text wrapped to the panel.
void labelled_text(const char* label, const std::string& text);
// "MoveAhead, RotateLeft x2"; "-" when empty.
std::string actions_text(const std::vector<core::Action>& actions);

}  // namespace cogddn::studio
