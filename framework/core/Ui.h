// Ui: the widgets a pass's renderUI() may use. The editor implements it with Dear ImGui; tests implement it to
// drive property edits. Each call returns true when the user changed the value.
#pragma once

#include <string>
#include <vector>

namespace ghost {

class Ui {
public:
    virtual ~Ui() = default;
    virtual bool checkbox(const std::string& label, bool& value) = 0;
    virtual bool sliderFloat(const std::string& label, float& value, float min, float max, bool logarithmic = false) = 0;
    virtual bool sliderInt(const std::string& label, int& value, int min, int max) = 0;
    // Drag boxes for values without a natural range; min == max means unbounded. By default shown read-only.
    virtual bool dragFloat(const std::string& label, float& value, float speed, float min = 0.f, float max = 0.f) {
        (void)speed, (void)min, (void)max;
        text(label + ": " + std::to_string(value));
        return false;
    }
    virtual bool dragInt(const std::string& label, int& value, float speed, int min = 0, int max = 0) {
        (void)speed, (void)min, (void)max;
        text(label + ": " + std::to_string(value));
        return false;
    }
    virtual bool combo(const std::string& label, std::string& value, const std::vector<std::string>& options) = 0;
    virtual bool color(const std::string& label, float rgb[3]) = 0;
    virtual void text(const std::string& text) = 0;
    // Text that must stand out (a failed shader compile, with file and line).
    virtual void errorText(const std::string& text) { this->text(text); }
    // What the widget drawn last is (a property's description, type and default): the editor shows it on hover.
    virtual void tooltip(const std::string& text) { (void)text; }
    // A section title (a pass's name above its properties).
    virtual void heading(const std::string& title) { text(title); }
    virtual bool button(const std::string& label) {
        (void)label;
        return false;
    }
};

}  // namespace ghost
