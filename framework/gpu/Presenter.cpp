// Presenter: surface, swapchain, frame synchronization, the display blit and screenshots (see Presenter.h).
#include "gpu/Presenter.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/Image.h"
#include "core/Log.h"
#include "gpu/Buffer.h"
#include "gpu/CommandList.h"
#include "gpu/Device.h"
#include "gpu/Texture.h"
#include "gpu/Vk.h"

namespace ghost::gpu {

namespace {

// The acquire semaphore is waited on at these stages: the first touch of a swapchain image is a clear or blit
// (transfer) or, with nothing to show, the overlay's render pass.
constexpr VkPipelineStageFlags2 kAcquireWaitStages =
    VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
constexpr VkPipelineStageFlags2 kTransfer = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;

const char* presentModeText(VkPresentModeKHR m) {
    switch (m) {
        case VK_PRESENT_MODE_IMMEDIATE_KHR:
            return "immediate";
        case VK_PRESENT_MODE_MAILBOX_KHR:
            return "mailbox";
        case VK_PRESENT_MODE_FIFO_KHR:
            return "fifo";
        case VK_PRESENT_MODE_FIFO_RELAXED_KHR:
            return "fifo-relaxed";
        default:
            return "other";
    }
}

bool isBgra(VkFormat f) {
    return f == VK_FORMAT_B8G8R8A8_UNORM;
}

}  // namespace

std::vector<std::string> Presenter::requiredInstanceExtensions() {
    uint32_t n = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&n);
    if (!names || n == 0)
        fail(
            "GLFW reports no Vulkan presentation support (glfwGetRequiredInstanceExtensions returned nothing): "
            "is a Vulkan loader with a window-system driver installed?");
    return std::vector<std::string>(names, names + n);
}

Presenter::Presenter(std::shared_ptr<Device> device, GLFWwindow* window, const PresenterDesc& desc)
    : mDevice(std::move(device)), mWindow(window), mDesc(desc) {
    GHOST_ASSERT(mWindow, "Presenter needs a window");
    VkResult r = glfwCreateWindowSurface(mDevice->vkInstance(), mWindow, nullptr, &mSurface);
    if (r != VK_SUCCESS)
        fail("cannot create a Vulkan surface for the window (", vkResultName(r),
             "): was the device created with Presenter::requiredInstanceExtensions()?");
    VkBool32 supported = VK_FALSE;
    VK_CHECK(vkGetPhysicalDeviceSurfaceSupportKHR(mDevice->vkPhysicalDevice(), mDevice->queueFamily(), mSurface,
                                                  &supported));
    if (!supported)
        fail("device '", mDevice->info().name, "' cannot present to this window from queue family ",
             mDevice->queueFamily());

    // A UNORM format: the display texture is already display-encoded, and ImGui's colours assume no sRGB encode.
    uint32_t n = 0;
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(mDevice->vkPhysicalDevice(), mSurface, &n, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(n);
    VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(mDevice->vkPhysicalDevice(), mSurface, &n, formats.data()));
    bool found = false;
    for (VkFormat want : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM})
        for (const auto& f : formats)
            if (!found && f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
                mFormat = f;
                found = true;
            }
    if (!found) fail("the window surface offers neither B8G8R8A8_UNORM nor R8G8B8A8_UNORM (", n, " formats)");
    VkFormatProperties fp;
    vkGetPhysicalDeviceFormatProperties(mDevice->vkPhysicalDevice(), mFormat.format, &fp);
    if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT))
        fail("device '", mDevice->info().name, "' cannot blit into the swapchain format ", formatName());

    // Present mode: FIFO is always there; without vsync prefer mailbox, then immediate.
    VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(mDevice->vkPhysicalDevice(), mSurface, &n, nullptr));
    std::vector<VkPresentModeKHR> modes(n);
    VK_CHECK(vkGetPhysicalDeviceSurfacePresentModesKHR(mDevice->vkPhysicalDevice(), mSurface, &n, modes.data()));
    mPresentMode = VK_PRESENT_MODE_FIFO_KHR;
    if (!mDesc.vsync)
        for (VkPresentModeKHR want : {VK_PRESENT_MODE_IMMEDIATE_KHR, VK_PRESENT_MODE_MAILBOX_KHR})
            if (std::find(modes.begin(), modes.end(), want) != modes.end()) mPresentMode = want;

    VkDevice dev = mDevice->vkDevice();
    VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    for (uint32_t i = 0; i < kFramesInFlight; ++i) {
        VK_CHECK(vkCreateSemaphore(dev, &si, nullptr, &mImageAcquired[i]));
        mDevice->setObjectName(uint64_t(mImageAcquired[i]), VK_OBJECT_TYPE_SEMAPHORE,
                               "image-acquired[" + std::to_string(i) + "]");
        mCommandLists[i] = mDevice->createCommandList("frame[" + std::to_string(i) + "]");
    }
    createSwapchain();
}

Presenter::~Presenter() {
    mDevice->waitIdle();
    for (auto& c : mCommandLists) c.reset();
    destroySwapchainResources();
    VkDevice dev = mDevice->vkDevice();
    if (mSwapchain) vkDestroySwapchainKHR(dev, mSwapchain, nullptr);
    for (auto s : mImageAcquired) vkDestroySemaphore(dev, s, nullptr);
    if (mSurface) vkDestroySurfaceKHR(mDevice->vkInstance(), mSurface, nullptr);
}

const char* Presenter::presentModeName() const {
    return presentModeText(mPresentMode);
}

std::string Presenter::formatName() const {
    return mFormat.format == VK_FORMAT_B8G8R8A8_UNORM ? "B8G8R8A8_UNORM" : "R8G8B8A8_UNORM";
}

void Presenter::destroySwapchainResources() {
    VkDevice dev = mDevice->vkDevice();
    for (auto v : mViews) vkDestroyImageView(dev, v, nullptr);
    for (auto s : mRenderFinished) vkDestroySemaphore(dev, s, nullptr);
    mViews.clear();
    mRenderFinished.clear();
    mImages.clear();
}

// (Re)builds the swapchain for the window's current size. Every frame in flight is finished first.
void Presenter::createSwapchain() {
    mDevice->waitIdle();
    VkDevice dev = mDevice->vkDevice();
    VkSurfaceCapabilitiesKHR caps;
    VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(mDevice->vkPhysicalDevice(), mSurface, &caps));
    VkExtent2D extent = caps.currentExtent;
    if (extent.width == UINT32_MAX) {  // the surface takes the swapchain's size: use the framebuffer's
        int w = 0, h = 0;
        glfwGetFramebufferSize(mWindow, &w, &h);
        extent.width = std::clamp(uint32_t(std::max(w, 1)), caps.minImageExtent.width, caps.maxImageExtent.width);
        extent.height = std::clamp(uint32_t(std::max(h, 1)), caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    const VkImageUsageFlags usage =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    if ((caps.supportedUsageFlags & usage) != usage)
        fail("the window surface does not support colour-attachment + transfer usage for its swapchain images");
    uint32_t imageCount = std::max(caps.minImageCount, kFramesInFlight + 1);
    if (caps.maxImageCount != 0) imageCount = std::min(imageCount, caps.maxImageCount);

    VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    ci.surface = mSurface;
    ci.minImageCount = imageCount;
    ci.imageFormat = mFormat.format;
    ci.imageColorSpace = mFormat.colorSpace;
    ci.imageExtent = extent;
    ci.imageArrayLayers = 1;
    ci.imageUsage = usage;
    ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    ci.preTransform = caps.currentTransform;
    ci.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                            ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                            : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
    ci.presentMode = mPresentMode;
    ci.clipped = VK_TRUE;
    ci.oldSwapchain = mSwapchain;
    VkSwapchainKHR swapchain = VK_NULL_HANDLE;
    VkResult r = vkCreateSwapchainKHR(dev, &ci, nullptr, &swapchain);
    if (r != VK_SUCCESS)
        fail("cannot create a ", extent.width, "x", extent.height, " swapchain (", vkResultName(r), ")");
    destroySwapchainResources();
    if (mSwapchain) vkDestroySwapchainKHR(dev, mSwapchain, nullptr);
    mSwapchain = swapchain;
    mExtent = extent;

    uint32_t n = 0;
    VK_CHECK(vkGetSwapchainImagesKHR(dev, mSwapchain, &n, nullptr));
    mImages.resize(n);
    VK_CHECK(vkGetSwapchainImagesKHR(dev, mSwapchain, &n, mImages.data()));
    VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    for (uint32_t i = 0; i < n; ++i) {
        VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        vi.image = mImages[i];
        vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
        vi.format = mFormat.format;
        vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView view;
        VK_CHECK(vkCreateImageView(dev, &vi, nullptr, &view));
        mViews.push_back(view);
        VkSemaphore s;
        VK_CHECK(vkCreateSemaphore(dev, &si, nullptr, &s));
        mDevice->setObjectName(uint64_t(s), VK_OBJECT_TYPE_SEMAPHORE, "render-finished[" + std::to_string(i) + "]");
        mRenderFinished.push_back(s);
        mDevice->setObjectName(uint64_t(mImages[i]), VK_OBJECT_TYPE_IMAGE, "swapchain[" + std::to_string(i) + "]");
    }
    mNeedRebuild = false;
    mGeneration++;
    log::debug("swapchain: ", mExtent.width, "x", mExtent.height, " ", formatName(), ", ", n, " images, present mode ",
               presentModeName());
}

bool Presenter::beginFrame() {
    GHOST_ASSERT(!mFrameOpen, "Presenter::beginFrame called twice without endFrame");
    int w = 0, h = 0;
    glfwGetFramebufferSize(mWindow, &w, &h);
    if (w <= 0 || h <= 0 || glfwGetWindowAttrib(mWindow, GLFW_ICONIFIED)) return false;  // minimized
    if (mNeedRebuild || uint32_t(w) != mExtent.width || uint32_t(h) != mExtent.height) createSwapchain();

    mSlot = uint32_t(mFrameCounter % kFramesInFlight);
    CommandList& cmd = *mCommandLists[mSlot];
    cmd.reset();  // waits for this slot's previous frame: its acquire semaphore and resources are free again
    VkResult r = vkAcquireNextImageKHR(mDevice->vkDevice(), mSwapchain, UINT64_MAX, mImageAcquired[mSlot],
                                       VK_NULL_HANDLE, &mImageIndex);
    if (r == VK_ERROR_OUT_OF_DATE_KHR) {
        mNeedRebuild = true;
        return false;
    }
    if (r == VK_SUBOPTIMAL_KHR)
        mNeedRebuild = true;  // still presentable: show it, rebuild before the next one
    else if (r != VK_SUCCESS)
        fail("vkAcquireNextImageKHR failed: ", vkResultName(r));
    mFrameCounter++;
    mFrameOpen = true;
    mScreenshotRequested = false;
    // Contents are discarded every frame; the first barrier chains to the acquire semaphore's wait stages.
    mImageState = {VK_IMAGE_LAYOUT_UNDEFINED, kAcquireWaitStages, VK_ACCESS_2_NONE};
    return true;
}

CommandList& Presenter::cmd() {
    GHOST_ASSERT(mFrameOpen, "Presenter::cmd outside beginFrame/endFrame");
    return *mCommandLists[mSlot];
}

void Presenter::transitionCurrentImage(VkImageLayout layout, VkPipelineStageFlags2 stage, VkAccessFlags2 access) {
    GHOST_ASSERT(mFrameOpen, "no open frame");
    CommandList& c = cmd();
    c.flushBarriers();
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = mImageState.stage;
    b.srcAccessMask = mImageState.access;
    b.dstStageMask = stage;
    b.dstAccessMask = access;
    b.oldLayout = mImageState.layout;
    b.newLayout = layout;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = mImages[mImageIndex];
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkDependencyInfo di{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    di.imageMemoryBarrierCount = 1;
    di.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(c.vkCommandBuffer(), &di);
    mImageState = {layout, stage, access};
}

void Presenter::drawTexture(Texture& display) {
    GHOST_ASSERT(mFrameOpen, "Presenter::drawTexture outside beginFrame/endFrame");
    if (display.type() != TextureType::Texture2D ||
        (display.format() != Format::RGBA8Unorm && display.format() != Format::RGBA32Float))
        fail("display texture '", display.name(), "' must be a 2D rgba8 or rgba32f texture, got ",
             gpu::formatName(display.format()));
    VkFormatProperties fp;
    vkGetPhysicalDeviceFormatProperties(mDevice->vkPhysicalDevice(), toVkFormat(display.format()), &fp);
    if (!(fp.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_SRC_BIT))
        fail("device '", mDevice->info().name, "' cannot blit from ", gpu::formatName(display.format()), " textures");
    const VkFilter filter = (fp.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT)
                                ? VK_FILTER_LINEAR
                                : VK_FILTER_NEAREST;
    CommandList& c = cmd();
    c.track(display, kTransfer, VK_ACCESS_2_TRANSFER_READ_BIT, false, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    transitionCurrentImage(VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT);

    // Fit: the largest rectangle of the display's aspect ratio, centred.
    const double scale = std::min(double(mExtent.width) / display.width(), double(mExtent.height) / display.height());
    const int32_t w = std::clamp(int32_t(std::lround(display.width() * scale)), 1, int32_t(mExtent.width));
    const int32_t h = std::clamp(int32_t(std::lround(display.height() * scale)), 1, int32_t(mExtent.height));
    const int32_t x0 = (int32_t(mExtent.width) - w) / 2, y0 = (int32_t(mExtent.height) - h) / 2;
    VkCommandBuffer cb = c.vkCommandBuffer();
    if (w != int32_t(mExtent.width) || h != int32_t(mExtent.height)) {
        VkClearColorValue black{};
        black.float32[3] = 1.f;
        VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(cb, mImages[mImageIndex], VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &range);
        transitionCurrentImage(VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT);
    }
    VkImageBlit region{};
    region.srcSubresource = region.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.srcOffsets[1] = {int32_t(display.width()), int32_t(display.height()), 1};
    region.dstOffsets[0] = {x0, y0, 0};
    region.dstOffsets[1] = {x0 + w, y0 + h, 1};
    vkCmdBlitImage(cb, display.vkImage(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, mImages[mImageIndex],
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, filter);
}

void Presenter::requestScreenshot() {
    GHOST_ASSERT(mFrameOpen, "Presenter::requestScreenshot outside beginFrame/endFrame");
    mScreenshotRequested = true;
}

std::optional<Image> Presenter::endFrame() {
    GHOST_ASSERT(mFrameOpen, "Presenter::endFrame without beginFrame");
    CommandList& c = cmd();
    VkCommandBuffer cb = c.vkCommandBuffer();
    if (mImageState.layout == VK_IMAGE_LAYOUT_UNDEFINED) {  // nothing drawn: present black, never garbage
        transitionCurrentImage(VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT);
        VkClearColorValue black{};
        black.float32[3] = 1.f;
        VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        vkCmdClearColorImage(cb, mImages[mImageIndex], VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &range);
    }

    // Screenshot: copy the final image into a readback buffer before it goes to the presentation engine.
    std::shared_ptr<Buffer> staging;
    if (mScreenshotRequested) {
        staging =
            mDevice->createBuffer({uint64_t(mExtent.width) * mExtent.height * 4, MemoryType::Readback, "screenshot"});
        transitionCurrentImage(VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, kTransfer, VK_ACCESS_2_TRANSFER_READ_BIT);
        c.track(*staging, kTransfer, VK_ACCESS_2_TRANSFER_WRITE_BIT, true);
        c.flushBarriers();
        VkBufferImageCopy region{};
        region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        region.imageExtent = {mExtent.width, mExtent.height, 1};
        vkCmdCopyImageToBuffer(cb, mImages[mImageIndex], VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging->vkBuffer(), 1,
                               &region);
        c.hostReadBarrier(*staging);
    }
    // To the presentation engine: the render-finished semaphore (signalled after all commands) carries the rest.
    transitionCurrentImage(VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE);
    mDevice->submit(c, mImageAcquired[mSlot], kAcquireWaitStages, mRenderFinished[mImageIndex]);
    mFrameOpen = false;

    VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    pi.waitSemaphoreCount = 1;
    pi.pWaitSemaphores = &mRenderFinished[mImageIndex];
    pi.swapchainCount = 1;
    pi.pSwapchains = &mSwapchain;
    pi.pImageIndices = &mImageIndex;
    VkResult r = mDevice->present(pi);
    if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR)
        mNeedRebuild = true;
    else if (r != VK_SUCCESS)
        fail("vkQueuePresentKHR failed: ", vkResultName(r));
    mFramesPresented++;

    if (!staging) return std::nullopt;
    c.wait();
    Image shot(mExtent.width, mExtent.height);
    const auto* px = static_cast<const uint8_t*>(staging->mapped());
    const bool bgra = isBgra(mFormat.format);
    for (size_t i = 0, n = size_t(mExtent.width) * mExtent.height; i < n; ++i) {
        const uint8_t* p = px + i * 4;
        float* q = &shot.rgba[i * 4];
        q[0] = (bgra ? p[2] : p[0]) / 255.f;
        q[1] = p[1] / 255.f;
        q[2] = (bgra ? p[0] : p[2]) / 255.f;
        q[3] = 1.f;  // the window is opaque; the swapchain's alpha is whatever the overlay left
    }
    return shot;
}

}  // namespace ghost::gpu
