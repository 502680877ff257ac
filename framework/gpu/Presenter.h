// Presenter: shows frames in a GLFW window. It owns the window's Vulkan surface and a swapchain (rebuilt when the
// window's framebuffer size changes or the surface reports out-of-date / suboptimal), and the per-frame
// synchronization of kFramesInFlight frames: each frame slot has its own CommandList (whose fence says the slot's
// previous frame is done) and image-acquired semaphore; each swapchain image has its own render-finished semaphore.
//
//   if (presenter.beginFrame()) {              // false: minimized or swapchain just rebuilt; skip this frame
//       auto& cmd = presenter.cmd();           // record the frame's work here (barriers tracked as usual)
//       presenter.drawTexture(*display);       // the display image, scaled to fit, borders cleared to black
//       imgui.render(cmd);                     // optional overlay (ImGuiRenderer)
//       presenter.requestScreenshot();         // optional: read this frame back
//       auto shot = presenter.endFrame();      // submit, present; the screenshot when one was requested
//   }
//
// The display texture holds display-referred values in [0,1] (tone-mapped, sRGB-encoded), as RGBA8Unorm
// (preferred) or RGBA32Float. The swapchain uses a UNORM format (B8G8R8A8 or R8G8B8A8), so those values reach the
// screen unchanged and ImGui's colours are right. Swapchain images are transitioned by hand here; the display
// texture goes through CommandList's tracking like any other texture.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace ghost {
struct Image;
}

namespace ghost::gpu {

class Device;
class CommandList;
class Buffer;
class Texture;

struct PresenterDesc {
    bool vsync = true;  // FIFO; otherwise MAILBOX, then IMMEDIATE, where the surface offers them
};

class Presenter {
public:
    static constexpr uint32_t kFramesInFlight = 2;

    // The instance extensions presentation needs (from GLFW; glfwInit must have succeeded).
    static std::vector<std::string> requiredInstanceExtensions();

    // The device must have been created with `presentation = true` and requiredInstanceExtensions().
    Presenter(std::shared_ptr<Device> device, GLFWwindow* window, const PresenterDesc& desc = {});
    ~Presenter();
    Presenter(const Presenter&) = delete;
    Presenter& operator=(const Presenter&) = delete;

    // Opens a frame: waits for the slot's previous frame, rebuilds the swapchain if the window changed, acquires
    // an image. Returns false (and opens nothing) when the window is minimized or the swapchain was out of date.
    bool beginFrame();
    // The open frame's command list (recording).
    CommandList& cmd();
    // Scales `display` to fit the swapchain image (aspect kept, centred, borders black).
    void drawTexture(Texture& display);
    // Reads the open frame's final image (after any overlay) back at endFrame.
    void requestScreenshot();
    // Submits the frame and presents it. Returns the screenshot (RGBA, [0,1]) when one was requested; that
    // waits for the frame to complete.
    std::optional<Image> endFrame();

    uint32_t width() const { return mExtent.width; }
    uint32_t height() const { return mExtent.height; }
    bool frameOpen() const { return mFrameOpen; }
    uint64_t framesPresented() const { return mFramesPresented; }
    // Changes every time the swapchain is rebuilt (overlays rebuild their framebuffers).
    uint64_t generation() const { return mGeneration; }
    const char* presentModeName() const;
    std::string formatName() const;

    // framework/gpu internals (ImGuiRenderer).
    VkFormat vkFormat() const { return mFormat.format; }
    uint32_t imageCount() const { return uint32_t(mImages.size()); }
    VkImageView vkImageView(uint32_t i) const { return mViews[i]; }
    uint32_t currentImage() const { return mImageIndex; }
    VkExtent2D vkExtent() const { return mExtent; }
    // Moves the open frame's image to `layout` for an access at `stage`, with a full barrier after the previous one.
    void transitionCurrentImage(VkImageLayout layout, VkPipelineStageFlags2 stage, VkAccessFlags2 access);

private:
    void createSwapchain();
    void destroySwapchainResources();

    struct ImageState {
        VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
        VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
        VkAccessFlags2 access = VK_ACCESS_2_NONE;
    };

    std::shared_ptr<Device> mDevice;
    GLFWwindow* mWindow = nullptr;
    PresenterDesc mDesc;
    VkSurfaceKHR mSurface = VK_NULL_HANDLE;
    VkSwapchainKHR mSwapchain = VK_NULL_HANDLE;
    VkSurfaceFormatKHR mFormat{};
    VkPresentModeKHR mPresentMode = VK_PRESENT_MODE_FIFO_KHR;
    VkExtent2D mExtent{0, 0};
    std::vector<VkImage> mImages;
    std::vector<VkImageView> mViews;
    std::vector<VkSemaphore> mRenderFinished;  // per swapchain image
    std::array<VkSemaphore, kFramesInFlight> mImageAcquired{};
    std::array<std::unique_ptr<CommandList>, kFramesInFlight> mCommandLists;
    bool mNeedRebuild = false;
    bool mFrameOpen = false;
    bool mScreenshotRequested = false;
    uint32_t mImageIndex = 0;
    uint32_t mSlot = 0;
    uint64_t mFrameCounter = 0;  // frames opened
    uint64_t mFramesPresented = 0;
    uint64_t mGeneration = 0;
    ImageState mImageState;
};

}  // namespace ghost::gpu
