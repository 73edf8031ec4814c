#pragma once
// Small ImGui helpers of the viewer's panel and dialogs (window half): text
// that wraps at the panel's edge, tooltips that wrap, fields whose labels fit
// (panel_layout.h). Needs an ImGui frame.

#include <imgui.h>

#include <string>

#include "app/viewer/panel_layout.h"

namespace voussoir::viewer {

// A tooltip for the last item, wrapped at about 32 em.
inline void item_tooltip(const char* text) {
  if (!ImGui::IsItemHovered()) return;
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32);
  ImGui::TextUnformatted(text);
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

inline void wrapped_text(const std::string& text, const ImVec4* color = nullptr) {
  if (color) ImGui::PushStyleColor(ImGuiCol_Text, *color);
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(text.c_str());
  ImGui::PopTextWrapPos();
  if (color) ImGui::PopStyleColor();
}

// Sets the width of the next field so that `label` fits beside it; a label too
// long for that is written above the field. Returns the label to give the field.
inline std::string fitted_label(const char* label, float preferred = 120.0f, float minimum = 70.0f) {
  const float label_width = ImGui::CalcTextSize(label).x;
  const FieldPlacement place = place_field(ImGui::GetContentRegionAvail().x, label_width,
                                           ImGui::GetStyle().ItemInnerSpacing.x, preferred, minimum);
  if (place.label_above) {
    ImGui::TextUnformatted(label);
    ImGui::SetNextItemWidth(place.field_width);
    return std::string("##") + label;
  }
  ImGui::SetNextItemWidth(place.field_width);
  return label;
}

inline float text_width(const std::string& text) { return ImGui::CalcTextSize(text.c_str()).x; }

}  // namespace voussoir::viewer
