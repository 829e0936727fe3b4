#include "apps/demo/demo_app.hpp"

#include <algorithm>
#include "engine/core/process_stats.hpp"

#include <fstream>
#include "engine/core/error.hpp"
#include "engine/vk/check.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <fmt/format.h>

namespace snell::demo {
namespace {

constexpr double kReportInterval_s = 1.0;

vk::ContextOptions context_options(const DemoOptions& o, const GlfwLibrary& glfw) {
  vk::ContextOptions c;
  c.validate = o.validate;
  c.device = o.device;
  c.instance_extensions = glfw.required_instance_extensions();
  c.swapchain = true;
  return c;
}

const char* kWindowTitle = "snell-demo";

} // namespace

DemoApp::DemoApp(const DemoOptions& options)
    : opts_(options),
      initial_(scene::load_scene(opts_.scene, opts_.overrides)),
      window_(glfw_, opts_.width > 0 ? opts_.width : initial_.render.width,
              opts_.height > 0 ? opts_.height : initial_.render.height, kWindowTitle),
      ctx_(context_options(opts_, glfw_)),
      surface_(ctx_, window_.handle()),
      swapchain_(ctx_, surface_.get(), uint32_t(opts_.width > 0 ? opts_.width : initial_.render.width),
                 uint32_t(opts_.height > 0 ? opts_.height : initial_.render.height)),
      camera_(initial_.camera),
      live_{{"water.model", scene::to_string(initial_.water.model)},
            {"techniques.fresnel", scene::to_string(initial_.techniques.fresnel)},
            {"render.msaa", std::to_string(initial_.render.msaa)},
            {"environment.parameterization", scene::to_string(initial_.environment.parameterization)},
            // The GPU's modes only: the reference is a CPU tracer, seconds a frame.
            {"techniques.refraction", initial_.techniques.refraction == scene::Techniques::Refraction::Double
                                          ? "double" : "single"}} {
  // The cube maps' update policy, one for every object the scene gives a cube map.
  for (size_t i = 0; i < initial_.objects.size(); ++i)
    if (initial_.objects[i].cube_map.enabled()) cube_objects_.push_back(i);
  // (live_ holds it once C is pressed; until then each object keeps the scene's.)
  // Per-pass times only where the device's timestamps are real (not lavapipe's).
  stats_.show_per_pass(render::profiling_mode_for(ctx_) == render::PassTimingMode::Timestamps);
  const VkDevice dev = ctx_.device();
  VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pi.queueFamilyIndex = ctx_.queue_family();
  VkCommandPool pool = VK_NULL_HANDLE;
  SNELL_VK(vkCreateCommandPool(dev, &pi, nullptr, &pool));
  pool_ = vk::UniqueCommandPool(dev, pool);
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  SNELL_VK(vkAllocateCommandBuffers(dev, &ai, &cmd_));
  ctx_.name(cmd_, VK_OBJECT_TYPE_COMMAND_BUFFER, "demo frame");

  VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore sem = VK_NULL_HANDLE;
  SNELL_VK(vkCreateSemaphore(dev, &si, nullptr, &sem));
  image_available_ = vk::UniqueSemaphore(dev, sem);
  ctx_.name(sem, VK_OBJECT_TYPE_SEMAPHORE, "image available");
  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  fi.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VkFence fence = VK_NULL_HANDLE;
  SNELL_VK(vkCreateFence(dev, &fi, nullptr, &fence));
  in_flight_ = vk::UniqueFence(dev, fence);
  ctx_.name(fence, VK_OBJECT_TYPE_FENCE, "frame in flight");

  fmt::print("snell-demo: {} on {} ({}x{} {}), {}\n", opts_.scene.string(), ctx_.device_name(),
             swapchain_.extent().width, swapchain_.extent().height,
             swapchain_.format() == VK_FORMAT_B8G8R8A8_UNORM ? "B8G8R8A8_UNORM" : "R8G8B8A8_UNORM", settings_line());
  if (swapchain_.valid()) rebuild_renderer();
}

DemoApp::~DemoApp() {
  // Nothing may be in use when the renderer, swapchain and sync objects go.
  if (ctx_.device() != VK_NULL_HANDLE) vkDeviceWaitIdle(ctx_.device());
}

scene::Scene DemoApp::make_scene() const {
  auto overrides = opts_.overrides;
  overrides.push_back(fmt::format("render.width={}", swapchain_.extent().width));
  overrides.push_back(fmt::format("render.height={}", swapchain_.extent().height));
  for (const auto& [field, value] : live_) {
    if (field != kCubePolicy) overrides.push_back(field + "=" + value);
    else
      for (const size_t i : cube_objects_) overrides.push_back(fmt::format("objects.{}.cube_map.update=\"{}\"", i, value));
  }
  auto s = scene::load_scene(opts_.scene, overrides);
  s.camera = camera_.camera();
  return s;
}

void DemoApp::rebuild_renderer() {
  // Build the new one first: if it throws, the old renderer stays usable.
  auto fresh = std::make_unique<render::Renderer>(ctx_, make_scene(), swapchain_.format());
  SNELL_VK(vkDeviceWaitIdle(ctx_.device()));
  collect_timings();
  renderer_ = std::move(fresh);
  for (const auto& w : renderer_->warnings()) fmt::print(stderr, "warning: {}\n", w);
  camera_dirty_ = false;
}

void DemoApp::switch_setting(const std::string& field, const std::string& value) {
  const std::string previous = live_.at(field);
  if (value == previous) return;
  live_[field] = value;
  try {
    rebuild_renderer();
    fmt::print("snell-demo: {} {}\n", field, value);
  } catch (const Error& e) {
    live_[field] = previous;
    fmt::print(stderr, "snell-demo: cannot switch to {} {}: {} (staying on {})\n", field, value, e.what(), previous);
  }
}

void DemoApp::cycle_setting(const std::string& field, const std::vector<std::string>& values) {
  const auto it = std::find(values.begin(), values.end(), live_.at(field));
  const size_t next = it == values.end() ? 0 : (size_t(it - values.begin()) + 1) % values.size();
  switch_setting(field, values[next]);
}

std::vector<int> parse_press(const std::string& text) {
  std::vector<int> keys;
  for (char c : text) {
    switch (c) {
      case '1': keys.push_back(GLFW_KEY_1); break;
      case '2': keys.push_back(GLFW_KEY_2); break;
      case '3': keys.push_back(GLFW_KEY_3); break;
      case 'f': case 'F': keys.push_back(GLFW_KEY_F); break;
      case 'm': case 'M': keys.push_back(GLFW_KEY_M); break;
      case 'p': case 'P': keys.push_back(GLFW_KEY_P); break;
      case 'g': case 'G': keys.push_back(GLFW_KEY_G); break;
      case 'c': case 'C': keys.push_back(GLFW_KEY_C); break;
      default: bad_input("--press '{}': '{}' is not a key the demo takes (1, 2, 3, F, M, P, G, C)", text, std::string(1, c));
    }
  }
  return keys;
}

std::string DemoApp::settings_line() const {
  const auto cubes = live_.find(kCubePolicy);
  return fmt::format("{}, fresnel {}, msaa {}, reflections {}, refraction {}{}", live_.at("water.model"),
                     live_.at("techniques.fresnel"), live_.at("render.msaa"),
                     live_.at("environment.parameterization"), live_.at("techniques.refraction"),
                     cube_objects_.empty()    ? ""
                     : cubes == live_.end() ? ", cube maps as the scene gives"
                                            : ", cube maps " + cubes->second);
}

void DemoApp::recreate_swapchain() {
  need_recreate_ = false;
  SNELL_VK(vkDeviceWaitIdle(ctx_.device()));
  collect_timings();
  renderer_.reset();  // its executor holds views of the old swapchain images
  int w = 0, h = 0;
  window_.framebuffer_size(w, h);
  if (swapchain_.recreate(uint32_t(w), uint32_t(h))) rebuild_renderer();
}

void DemoApp::handle_input(const InputEvents& events, double dt) {
  FlyInput in;
  auto axis = [&](int plus, int minus) { return (window_.key_down(plus) ? 1.0 : 0.0) - (window_.key_down(minus) ? 1.0 : 0.0); };
  in.forward = axis(GLFW_KEY_W, GLFW_KEY_S);
  in.right = axis(GLFW_KEY_D, GLFW_KEY_A);
  in.up = axis(GLFW_KEY_Q, GLFW_KEY_E);
  in.fast = window_.key_down(GLFW_KEY_LEFT_SHIFT) || window_.key_down(GLFW_KEY_RIGHT_SHIFT);
  in.drag_dx = events.drag_dx;
  in.drag_dy = events.drag_dy;
  if (camera_.update(in, dt)) camera_dirty_ = true;
}

void DemoApp::collect_timings() {
  if (!timings_pending_ || !renderer_) return;
  timings_pending_ = false;
  stats_.add(renderer_->executor().timings());
}

bool DemoApp::draw_frame(double t) {
  const VkDevice dev = ctx_.device();
  VkFence fence = in_flight_;
  SNELL_VK(vkWaitForFences(dev, 1, &fence, VK_TRUE, UINT64_MAX));
  collect_timings();

  if (camera_dirty_) {
    renderer_->set_camera(camera_.camera());
    camera_dirty_ = false;
  }

  uint32_t index = 0;
  VkResult acquired = vkAcquireNextImageKHR(dev, swapchain_.get(), UINT64_MAX, image_available_, VK_NULL_HANDLE, &index);
  if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
    need_recreate_ = true;
    return false;
  }
  if (acquired == VK_SUBOPTIMAL_KHR) need_recreate_ = true;  // present this one, then recreate
  else SNELL_VK(acquired);

  render::DisplayTarget target{swapchain_.image(index), swapchain_.spec(),
                               {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, 0, VK_IMAGE_LAYOUT_UNDEFINED},
                               {VK_PIPELINE_STAGE_2_NONE, 0, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR}};
  auto frame = renderer_->build_frame(t, /*capture*/ false, target);

  SNELL_VK(vkResetFences(dev, 1, &fence));
  SNELL_VK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  SNELL_VK(vkBeginCommandBuffer(cmd_, &bi));
  renderer_->record(frame, cmd_);  // every barrier, including the one to PRESENT_SRC, comes from the graph
  SNELL_VK(vkEndCommandBuffer(cmd_));

  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = image_available_;
  wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  signal.semaphore = swapchain_.render_finished(index);
  signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkCommandBufferSubmitInfo cb{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cb.commandBuffer = cmd_;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.waitSemaphoreInfoCount = 1;
  submit.pWaitSemaphoreInfos = &wait;
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &cb;
  submit.signalSemaphoreInfoCount = 1;
  submit.pSignalSemaphoreInfos = &signal;
  SNELL_VK(vkQueueSubmit2(ctx_.queue(), 1, &submit, fence));
  timings_pending_ = true;

  VkSemaphore finished = swapchain_.render_finished(index);
  VkSwapchainKHR sc = swapchain_.get();
  VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &finished;
  pi.swapchainCount = 1;
  pi.pSwapchains = &sc;
  pi.pImageIndices = &index;
  VkResult presented = vkQueuePresentKHR(ctx_.queue(), &pi);
  if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR) need_recreate_ = true;
  else SNELL_VK(presented);
  return true;
}

void DemoApp::report(double now_s) {
  if (now_s - last_report_s_ < kReportInterval_s) return;
  const double fps = (presented_ - presented_at_report_) / (now_s - last_report_s_);
  const auto& p = camera_.camera().position;
  const auto line = fmt::format("{} | {:.1f} fps | {} | camera ({:.1f}, {:.1f}, {:.1f}) yaw {:.0f} pitch {:.0f}",
                                settings_line(), fps, stats_.summary(), p.x, p.y, p.z, camera_.yaw_deg(),
                                camera_.pitch_deg());
  window_.set_title(fmt::format("{} | {}", kWindowTitle, line));
  fmt::print("{}\n", line);
  std::fflush(stdout);
  stats_.clear();
  last_report_s_ = now_s;
  presented_at_report_ = presented_;
}

int DemoApp::run() {
  std::ofstream frame_log;
  if (!opts_.frame_log.empty()) {
    frame_log.open(opts_.frame_log);
    if (!frame_log) bad_input("snell-demo: --frame-log {}: cannot open for writing", opts_.frame_log.string());
  }
  start_ = std::chrono::steady_clock::now();
  last_report_s_ = 0;
  auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); };
  double previous = 0;
  long attempts = 0;
  size_t pressed = 0;  // --press keys injected so far, one per presented frame
  while (!window_.should_close()) {
    auto events = window_.take_events();
    if (pressed < opts_.press.size() && presented_ > long(pressed)) events.pressed.push_back(opts_.press[pressed++]);
    for (int key : events.pressed) {
      if (key == GLFW_KEY_ESCAPE) window_.request_close();
      if (key == GLFW_KEY_1) switch_setting("water.model", "sines");
      if (key == GLFW_KEY_2) switch_setting("water.model", "gerstner");
      if (key == GLFW_KEY_3) switch_setting("water.model", "fft");
      if (key == GLFW_KEY_F) cycle_setting("techniques.fresnel", {"schlick", "exact", "cg"});
      if (key == GLFW_KEY_M) cycle_setting("render.msaa", {"1", "4"});
      if (key == GLFW_KEY_P)
        cycle_setting("environment.parameterization", {"cube", "sphere", "dual-paraboloid", "latlong"});
      if (key == GLFW_KEY_G) cycle_setting("techniques.refraction", {"single", "double"});
      if (key == GLFW_KEY_C && !cube_objects_.empty()) {
        if (!live_.count(kCubePolicy)) live_[kCubePolicy] = initial_.objects[cube_objects_.front()].cube_map.update;
        cycle_setting(kCubePolicy, {"every-frame", "faces-per-frame:2", "once", "none"});
      }
    }
    if (events.resized) need_recreate_ = true;
    const double now = seconds();
    handle_input(events, now - previous);
    previous = now;
    if (need_recreate_ || !swapchain_.valid()) recreate_swapchain();
    if (!swapchain_.valid()) {  // minimised: nothing to draw into
      window_.wait_events();
      continue;
    }
    if (draw_frame(now)) {
      ++presented_;
      if (frame_log.is_open())
        frame_log << fmt::format("{{\"frame\": {}, \"rss_kib\": {}, \"vulkan_objects\": {}}}\n", presented_ - 1,
                                 resident_kib(), vk::live_objects().load())
                  << std::flush;
    }
    report(now);
    if (opts_.frames > 0 && presented_ >= opts_.frames) break;
    if (opts_.frames > 0 && ++attempts > 100L * opts_.frames + 1000)
      fail(ErrorKind::Internal, "--frames {}: only {} frame(s) presented after {} attempts", opts_.frames, presented_,
           attempts);
  }
  SNELL_VK(vkDeviceWaitIdle(ctx_.device()));
  collect_timings();
  if (stats_.frames() > 0)
    fmt::print("{} | {} frame(s) presented | last interval: {}\n", settings_line(), presented_,
               stats_.summary());
  if (opts_.validate && ctx_.validation_message_count() > 0) {
    fmt::print(stderr, "snell-demo: {} validation message(s)\n", ctx_.validation_message_count());
    return 3;
  }
  return 0;
}

} // namespace snell::demo
