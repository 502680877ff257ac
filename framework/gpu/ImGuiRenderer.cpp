// ImGuiRenderer: ImGui context, GLFW and Vulkan backends, render pass and framebuffers (see ImGuiRenderer.h).
#include "gpu/ImGuiRenderer.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include "core/Error.h"
#include "gpu/CommandList.h"
#include "gpu/Device.h"
#include "gpu/Presenter.h"
#include "gpu/Vk.h"

namespace ghost::gpu {

namespace {

void checkImGuiVk(VkResult r) {
    if (r != VK_SUCCESS) fail("Dear ImGui's Vulkan backend: a Vulkan call returned ", vkResultName(r));
}

}  // namespace

ImGuiRenderer::ImGuiRenderer(std::shared_ptr<Device> device, Presenter& presenter, GLFWwindow* window)
    : mDevice(std::move(device)), mPresenter(presenter) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // no imgui.ini in the working directory: layouts come from the program
    ImGui::StyleColorsDark();
    if (!ImGui_ImplGlfw_InitForVulkan(window, true)) fail("Dear ImGui's GLFW backend failed to initialize");

    VkDevice dev = mDevice->vkDevice();
    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}};
    VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    pi.maxSets = 16;
    pi.poolSizeCount = 1;
    pi.pPoolSizes = sizes;
    VK_CHECK(vkCreateDescriptorPool(dev, &pi, nullptr, &mPool));

    // The panels draw over the image the presenter put there: load it, keep it in COLOR_ATTACHMENT_OPTIMAL
    // (the presenter moves the image in and out by hand).
    VkAttachmentDescription color{};
    color.format = mPresenter.vkFormat();
    color.samples = VK_SAMPLE_COUNT_1_BIT;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    color.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &ref;
    VkSubpassDependency deps[2] = {};
    deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    deps[0].dstSubpass = 0;
    deps[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[0].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[1].srcSubpass = 0;
    deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[1].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[1].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    VkRenderPassCreateInfo ri{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    ri.attachmentCount = 1;
    ri.pAttachments = &color;
    ri.subpassCount = 1;
    ri.pSubpasses = &subpass;
    ri.dependencyCount = 2;
    ri.pDependencies = deps;
    VK_CHECK(vkCreateRenderPass(dev, &ri, nullptr, &mRenderPass));
    mDevice->setObjectName(uint64_t(mRenderPass), VK_OBJECT_TYPE_RENDER_PASS, "imgui");

    ImGui_ImplVulkan_InitInfo init{};
    init.Instance = mDevice->vkInstance();
    init.PhysicalDevice = mDevice->vkPhysicalDevice();
    init.Device = dev;
    init.QueueFamily = mDevice->queueFamily();
    init.Queue = mDevice->vkQueue();
    init.DescriptorPool = mPool;
    init.Subpass = 0;
    // The backend keeps ImageCount vertex/index buffer sets and cycles through them per frame; more sets than
    // frames in flight keeps it from overwriting buffers the GPU still reads.
    init.MinImageCount = 2;
    init.ImageCount = Presenter::kFramesInFlight + 1;
    init.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    init.CheckVkResultFn = &checkImGuiVk;
    if (!ImGui_ImplVulkan_Init(&init, mRenderPass)) fail("Dear ImGui's Vulkan backend failed to initialize");

    // Font atlas upload, synchronously.
    auto cmd = mDevice->createCommandList("imgui-fonts");
    if (!ImGui_ImplVulkan_CreateFontsTexture(cmd->vkCommandBuffer())) fail("Dear ImGui: font texture upload failed");
    mDevice->submitAndWait(*cmd);
    ImGui_ImplVulkan_DestroyFontUploadObjects();
    rebuildFramebuffers();
}

ImGuiRenderer::~ImGuiRenderer() {
    mDevice->waitIdle();
    if (mFrameStarted) ImGui::EndFrame();
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    destroyFramebuffers();
    VkDevice dev = mDevice->vkDevice();
    vkDestroyRenderPass(dev, mRenderPass, nullptr);
    vkDestroyDescriptorPool(dev, mPool, nullptr);
}

void ImGuiRenderer::destroyFramebuffers() {
    for (auto fb : mFramebuffers) vkDestroyFramebuffer(mDevice->vkDevice(), fb, nullptr);
    mFramebuffers.clear();
}

// The presenter waited for the device before it rebuilt the swapchain, so the old framebuffers are idle.
void ImGuiRenderer::rebuildFramebuffers() {
    destroyFramebuffers();
    const VkExtent2D extent = mPresenter.vkExtent();
    for (uint32_t i = 0; i < mPresenter.imageCount(); ++i) {
        VkImageView view = mPresenter.vkImageView(i);
        VkFramebufferCreateInfo fi{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        fi.renderPass = mRenderPass;
        fi.attachmentCount = 1;
        fi.pAttachments = &view;
        fi.width = extent.width;
        fi.height = extent.height;
        fi.layers = 1;
        VkFramebuffer fb;
        VK_CHECK(vkCreateFramebuffer(mDevice->vkDevice(), &fi, nullptr, &fb));
        mFramebuffers.push_back(fb);
    }
    mGeneration = mPresenter.generation();
}

void ImGuiRenderer::newFrame() {
    GHOST_ASSERT(!mFrameStarted, "ImGuiRenderer::newFrame twice without render/discardFrame");
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    mFrameStarted = true;
}

void ImGuiRenderer::discardFrame() {
    if (!mFrameStarted) return;
    ImGui::EndFrame();
    mFrameStarted = false;
}

void ImGuiRenderer::render(CommandList& cmd) {
    GHOST_ASSERT(mFrameStarted, "ImGuiRenderer::render without newFrame");
    GHOST_ASSERT(mPresenter.frameOpen(), "ImGuiRenderer::render needs an open presenter frame");
    ImGui::Render();
    mFrameStarted = false;
    if (mGeneration != mPresenter.generation()) rebuildFramebuffers();
    mPresenter.transitionCurrentImage(VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                      VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                      VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    VkRenderPassBeginInfo bi{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    bi.renderPass = mRenderPass;
    bi.framebuffer = mFramebuffers[mPresenter.currentImage()];
    bi.renderArea = {{0, 0}, mPresenter.vkExtent()};
    VkCommandBuffer cb = cmd.vkCommandBuffer();
    vkCmdBeginRenderPass(cb, &bi, VK_SUBPASS_CONTENTS_INLINE);
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cb);
    vkCmdEndRenderPass(cb);
}

bool ImGuiRenderer::wantsMouse() const {
    return ImGui::GetIO().WantCaptureMouse;
}
bool ImGuiRenderer::wantsKeyboard() const {
    return ImGui::GetIO().WantCaptureKeyboard;
}

}  // namespace ghost::gpu
