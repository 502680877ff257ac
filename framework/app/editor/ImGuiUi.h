// ImGuiUi: ghost::Ui (the widgets a pass's renderUI may use) drawn with Dear ImGui, for the editor's panels.
#pragma once

#include "core/Ui.h"

namespace ghost::editor {

class ImGuiUi : public Ui {
public:
    bool checkbox(const std::string& label, bool& value) override;
    bool sliderFloat(const std::string& label, float& value, float min, float max, bool logarithmic = false) override;
    bool sliderInt(const std::string& label, int& value, int min, int max) override;
    bool dragFloat(const std::string& label, float& value, float speed, float min, float max) override;
    bool dragInt(const std::string& label, int& value, float speed, int min, int max) override;
    bool combo(const std::string& label, std::string& value, const std::vector<std::string>& options) override;
    bool color(const std::string& label, float rgb[3]) override;
    void text(const std::string& text) override;
    void errorText(const std::string& text) override;
    void tooltip(const std::string& text) override;
    void heading(const std::string& title) override;
    bool button(const std::string& label) override;
};

}  // namespace ghost::editor
