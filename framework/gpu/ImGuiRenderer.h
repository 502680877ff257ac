// ImGuiRenderer: Dear ImGui on top of a Presenter's swapchain. It owns the ImGui context, the GLFW platform
// backend (which installs its input callbacks, chaining any set before it) and the Vulkan renderer backend: a
// descriptor pool, a render pass for the swapchain format (loadOp LOAD, so the displayed image stays underneath),
// one framebuffer per swapchain image (rebuilt when the swapchain is), and the font texture.
//
//   imgui.newFrame();            // after glfwPollEvents; then any ImGui:: calls
//   presenter.drawTexture(...);  // the image under the panels
//   imgui.render(cmd);           // ends the ImGui frame and draws it into the current swapchain image
//
// ImGui 1.86's Vulkan backend cannot show user textures (ImGui::Image); the rendered image goes underneath.
// One ImGuiRenderer per process (ImGui's backends keep global state).
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <vector>

struct GLFWwindow;

namespace ghost::gpu {

class Device;
class CommandList;
class Presenter;

class ImGuiRenderer {
public:
    ImGuiRenderer(std::shared_ptr<Device> device, Presenter& presenter, GLFWwindow* window);
    ~ImGuiRenderer();
    ImGuiRenderer(const ImGuiRenderer&) = delete;
    ImGuiRenderer& operator=(const ImGuiRenderer&) = delete;

    // Starts an ImGui frame.
    void newFrame();
    // Ends the ImGui frame and records its drawing over the presenter's open frame.
    void render(CommandList& cmd);
    // Ends the ImGui frame without drawing (a frame that is skipped after newFrame()).
    void discardFrame();
    // Whether ImGui is using the mouse / keyboard this frame (camera input should then be ignored).
    bool wantsMouse() const;
    bool wantsKeyboard() const;

private:
    void rebuildFramebuffers();
    void destroyFramebuffers();

    std::shared_ptr<Device> mDevice;
    Presenter& mPresenter;
    VkDescriptorPool mPool = VK_NULL_HANDLE;
    VkRenderPass mRenderPass = VK_NULL_HANDLE;
    std::vector<VkFramebuffer> mFramebuffers;
    uint64_t mGeneration = 0;
    bool mFrameStarted = false;
};

}  // namespace ghost::gpu
