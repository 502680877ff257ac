// ImGuiUi: ghost::Ui on Dear ImGui widgets.
#include "editor/ImGuiUi.h"

#include <imgui.h>

namespace ghost::editor {

bool ImGuiUi::checkbox(const std::string& label, bool& value) {
    return ImGui::Checkbox(label.c_str(), &value);
}

bool ImGuiUi::sliderFloat(const std::string& label, float& value, float min, float max, bool logarithmic) {
    return ImGui::SliderFloat(label.c_str(), &value, min, max, "%.3f",
                              logarithmic ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None);
}

bool ImGuiUi::sliderInt(const std::string& label, int& value, int min, int max) {
    return ImGui::SliderInt(label.c_str(), &value, min, max);
}

bool ImGuiUi::dragFloat(const std::string& label, float& value, float speed, float min, float max) {
    return ImGui::DragFloat(label.c_str(), &value, speed, min, max, "%.4g");
}

bool ImGuiUi::dragInt(const std::string& label, int& value, float speed, int min, int max) {
    return ImGui::DragInt(label.c_str(), &value, speed, min, max);
}

bool ImGuiUi::combo(const std::string& label, std::string& value, const std::vector<std::string>& options) {
    bool changed = false;
    if (ImGui::BeginCombo(label.c_str(), value.c_str())) {
        for (const auto& o : options) {
            const bool selected = o == value;
            if (ImGui::Selectable(o.c_str(), selected) && !selected) {
                value = o;
                changed = true;
            }
            if (selected) ImGui::SetItemDefaultFocus();
        }
        ImGui::EndCombo();
    }
    return changed;
}

bool ImGuiUi::color(const std::string& label, float rgb[3]) {
    return ImGui::ColorEdit3(label.c_str(), rgb);
}

void ImGuiUi::text(const std::string& text) {
    ImGui::TextUnformatted(text.c_str());
}

void ImGuiUi::errorText(const std::string& text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.f, 0.35f, 0.3f, 1.f));
    ImGui::TextWrapped("%s", text.c_str());
    ImGui::PopStyleColor();
}

// Shown while the last item is hovered, wrapped (a property's description can run to a few sentences).
void ImGuiUi::tooltip(const std::string& text) {
    if (text.empty() || !ImGui::IsItemHovered()) return;
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.f);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

void ImGuiUi::heading(const std::string& title) {
    ImGui::Separator();
    ImGui::TextUnformatted(title.c_str());
}

bool ImGuiUi::button(const std::string& label) { return ImGui::Button(label.c_str()); }

}  // namespace ghost::editor
